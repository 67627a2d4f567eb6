metric: {k_config: 1.2, k_base: 0.4, arm: max, profile: trapezoid}
