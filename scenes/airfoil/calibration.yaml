# C-space metric constants fitted by `manitour validate-metric` on 200 pairs
# (Spearman 0.821, Pearson 0.921 after calibration). A scene names this file as
# metric: {calibration: FILE}.
metric: {k_config: 0.640474, k_base: 0, arm: l2}
