"""manitour: task sequencing for a mobile manipulator, from Python.

    import manitour
    scene = manitour.Scene.load("scenes/pylon/scene.yaml")
    plan = manitour.plan(scene, seed=1, progress=print)
    plan.save("out/plan.json")
    r = manitour.replay(plan, video="out/video.mp4")
    tour, cost, stats = manitour.gtsp.solve(costs, clusters, time_limit=2.0)

Units are SI (m, rad, s); quaternions are (w, x, y, z); vectors and matrices are numpy arrays.
Bad input raises ValueError with the command line's message (naming the file, line or field).
`python3 -m manitour.sweep --help` runs studies over scenes × seeds × methods on Dask.
"""
from ._manitour import (  # noqa: F401
    CspaceMetric,
    Part,
    Plan,
    Replay,
    Robot,
    Scene,
    Tasks,
    TspaceMetric,
    __version__,
    gtsp,
    ik,
    plan,
    replay,
)

import sys as _sys

# `import manitour.gtsp` / `import manitour.ik` work like `from manitour import gtsp`.
_sys.modules[__name__ + ".gtsp"] = gtsp
_sys.modules[__name__ + ".ik"] = ik

__all__ = [
    "CspaceMetric", "Part", "Plan", "Replay", "Robot", "Scene", "Tasks", "TspaceMetric",
    "gtsp", "ik", "plan", "replay", "__version__",
]
