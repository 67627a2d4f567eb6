"""manitour.gtsp: the native solver on GTSP-LIB files and numpy matrices."""
import itertools
import json

import numpy as np
import pytest

from manitour import gtsp
from conftest import SOURCE_DIR, run_cli

DATA = SOURCE_DIR / "tests" / "data" / "gtsplib"
# Published optimal tour lengths (GTSP-LIB, Fischetti, Salazar & Toth 1997; the benchmark's
# optimum table, column `value`).
OPTIMA = {"3burma14": 1805, "4br17": 31, "4gr17": 1309, "6bays29": 822, "11eil51": 174}


@pytest.mark.parametrize("name", sorted(OPTIMA))
def test_solve_reaches_the_published_optimum_of_a_gtsplib_file(name):
    tour, cost, stats = gtsp.solve(str(DATA / f"{name}.gtsp"), seed=1, max_iterations=2000)
    inst = gtsp.read(str(DATA / f"{name}.gtsp"))
    assert inst.tour_problem(tour) == ""
    assert cost == OPTIMA[name]
    assert inst.tour_cost(tour) == cost
    assert stats["clusters"] == inst.num_clusters and stats["vertices"] == inst.num_vertices


@pytest.mark.parametrize("name", ["4br17", "6bays29"])
def test_exact_solver_proves_the_optimum_of_the_matrix(name):
    inst = gtsp.read(str(DATA / f"{name}.gtsp"))
    tour, cost = gtsp.solve_exact(inst.costs, inst.cluster_of_vertex)
    assert cost == OPTIMA[name]
    h_tour, h_cost, _ = gtsp.solve(inst.costs, inst.clusters, seed=2, max_iterations=2000)
    assert h_cost == cost


def brute_force(costs, clusters):
    """The optimum by enumeration: every cluster order (first cluster fixed) × vertex choice."""
    m = len(clusters)
    best = np.inf
    for order in itertools.permutations(range(1, m)):
        seq = [clusters[0]] + [clusters[c] for c in order]
        for choice in itertools.product(*seq):
            best = min(best, sum(costs[choice[i], choice[(i + 1) % m]] for i in range(m)))
    return best


def test_solve_on_a_random_asymmetric_matrix_matches_brute_force():
    rng = np.random.default_rng(7)
    n, m = 12, 5
    costs = rng.uniform(1.0, 100.0, size=(n, n))
    cluster_ids = np.concatenate([np.arange(m), rng.integers(0, m, size=n - m)])
    clusters = [np.flatnonzero(cluster_ids == c).tolist() for c in range(m)]
    tour, cost, _ = gtsp.solve(costs, cluster_ids, seed=3, max_iterations=3000)
    assert sorted(cluster_ids[tour]) == list(range(m))
    assert cost == pytest.approx(sum(costs[tour[i], tour[(i + 1) % m]] for i in range(m)))
    assert cost == pytest.approx(brute_force(costs, clusters))


def test_warm_start_is_never_worsened_and_must_be_a_tour():
    inst = gtsp.read(str(DATA / "11eil51.gtsp"))
    warm = [c[0] for c in inst.clusters]
    tour, cost, stats = gtsp.solve(inst, warm_start=warm, seed=1, max_iterations=50)
    assert cost <= inst.tour_cost(warm)
    assert stats["initial_cost"] == inst.tour_cost(warm)
    with pytest.raises(ValueError, match="warm_start"):
        gtsp.solve(inst, warm_start=warm[:-1])


def test_same_seed_and_iterations_give_the_same_tour():
    path = str(DATA / "11eil51.gtsp")
    a = gtsp.solve(path, seed=5, max_iterations=300)
    b = gtsp.solve(path, seed=5, max_iterations=300)
    assert np.array_equal(a[0], b[0]) and a[1] == b[1]


def test_write_then_read_keeps_costs_and_clusters(tmp_path):
    rng = np.random.default_rng(1)
    costs = rng.integers(1, 50, size=(7, 7)).astype(float)
    inst = gtsp.Instance(costs, [[0, 1], [2, 3, 4], [5], [6]])
    gtsp.write(inst, str(tmp_path / "x.gtsp"), name="x")
    back = gtsp.read(str(tmp_path / "x.gtsp"))
    np.fill_diagonal(costs, 0)
    assert np.array_equal(back.costs, costs)
    assert [c.tolist() for c in back.clusters] == [[0, 1], [2, 3, 4], [5], [6]]
    assert gtsp.solve(back, seed=1)[1] == gtsp.solve(inst, seed=1)[1]


def test_python_and_cli_solve_agree(tmp_path):
    p = run_cli("gtsp", "solve", DATA / "6bays29.gtsp", "--seed", 1, "--json")
    cli = json.loads(p.stdout)
    tour, cost, _ = gtsp.solve(str(DATA / "6bays29.gtsp"), seed=1)
    assert cost == cli["cost"] == OPTIMA["6bays29"]
    inst = gtsp.read(str(DATA / "6bays29.gtsp"))
    assert inst.tour_cost(np.asarray(cli["tour"]) - 1) == cost  # the CLI's ids are 1-based


def test_bad_input_raises_value_error_naming_the_fault(tmp_path):
    bad = tmp_path / "bad.gtsp"
    bad.write_text("NAME: bad\nTYPE: GTSP\nDIMENSION: 3\nGTSP_SETS: 2\nEDGE_WEIGHT_TYPE: EUC_2D\n"
                   "NODE_COORD_SECTION\n1 0 0\n2 1 x\n")
    with pytest.raises(ValueError, match=r"bad\.gtsp:\d+"):
        gtsp.read(str(bad))
    with pytest.raises(ValueError, match=r"missing\.gtsp"):
        gtsp.solve(str(tmp_path / "missing.gtsp"))
    with pytest.raises(ValueError, match="square"):
        gtsp.solve(np.zeros((3, 4)), [0, 1, 2])
    with pytest.raises(ValueError, match="clusters"):
        gtsp.solve(np.ones((3, 3)), [0, 1])
    with pytest.raises(ValueError, match="finite|non-finite"):
        gtsp.solve(np.full((3, 3), np.nan), [0, 1, 2])
    with pytest.raises(ValueError, match="mode"):
        gtsp.solve(np.ones((3, 3)), [0, 1, 2], mode="fastest")
