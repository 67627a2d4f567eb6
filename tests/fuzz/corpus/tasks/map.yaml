tasks:
  - {name: a, xyz: [1, 2, 3], quat: [1, 0, 0, 0]}
  - {name: b, xyz: [0.1, 0.2, 0.3], quat: [0, 0, 0, 1]}
