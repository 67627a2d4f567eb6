- {name: a, xyz: [1, 2, 3], quat: [1, 0, 0, 0]}
