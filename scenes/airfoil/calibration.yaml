# C-space metric constants fitted by `manitour validate-metric` on 200 pairs
# (Spearman 0.920, Pearson 0.969 after calibration). A scene names this file as
# metric: {calibration: FILE}.
metric: {k_config: 0.896283, k_base: 0, arm: l2, profile: trapezoid}
