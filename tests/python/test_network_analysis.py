"""gouge.analyze on hand-built networks given as numpy arrays, against answers worked out by
hand from the definitions (docs/analysis.md): the network at F_t holds the contacts with
F >= F_t; F_c is the largest F_t at which a cluster of gouge particles touches both boundaries;
K+1 is the size of that cluster."""
import numpy as np
import pytest

import gouge

BOTTOM, TOP = -1, -2  # wall ids as a contact's second end


def two_chains():
    """Particles 0-1-2 and 3-4-5, each from the bottom wall to the top wall. Chain A's weakest
    link is 3 N, chain B's 2 N, so F_c = 3 N with chain A alone; at 2 N both span."""
    ends = np.array([[0, BOTTOM], [0, 1], [1, 2], [2, TOP],
                     [3, BOTTOM], [3, 4], [4, 5], [5, TOP]])
    forces = np.array([5.0, 3.0, 4.0, 6.0,
                       2.5, 2.0, 7.0, 8.0])
    return ends, forces


def test_two_chains_threshold_size_and_particles():
    ends, forces = two_chains()
    a = gouge.analyze(ends=ends, forces=forces, thresholds=["0.5Fc", "2N"])
    assert a.F_c == 3.0
    assert a.K_plus_1 == 3
    assert a.F_max == 8.0
    assert a.F_mean == pytest.approx(forces.mean())
    assert a.F_c_over_F_max == pytest.approx(3.0 / 8.0)
    assert [list(c) for c in a.spanning_clusters("1Fc")] == [[0, 1, 2]]
    # at 1.5 N (0.5 F_c) and at 2 N both chains span: two distinct clusters, three particles each
    for name in ("0.5Fc", "2N"):
        assert sorted(map(list, a.spanning_clusters(name))) == [[0, 1, 2], [3, 4, 5]]
        assert a.threshold(name)["spanning_clusters"] == 2
    assert a.threshold("2N")["F_t"] == 2.0
    assert a["network_contacts_at_F_c"] == 6  # every contact with F >= 3 N: chain A's 4, B's 7 and 8


def test_force_vectors_give_their_magnitude():
    ends, forces = two_chains()
    # each force as a 3-4-5 triangle scaled to the same magnitude
    vectors = np.column_stack([0.6 * forces, 0.8 * forces, np.zeros_like(forces)])
    by_vector = gouge.analyze(ends=ends, forces=vectors)
    assert by_vector.F_c == pytest.approx(3.0)
    assert by_vector.K_plus_1 == 3
    assert by_vector.F_max == pytest.approx(8.0)


def test_boundary_particles_instead_of_walls():
    # a plate particle is a boundary flag, not a node: 0 and 1 touch bottom plate particle 3
    # and top plate particle 4 through the gouge chain 0-1-2.
    ends = np.array([[3, 0], [0, 1], [1, 2], [2, 4], [3, 4]])
    forces = np.array([1.0, 2.0, 3.0, 4.0, 100.0])  # plate-plate: not in the network
    a = gouge.analyze(ends=ends, forces=forces, top=[4], bottom=[3])
    assert a.F_c == 1.0 and a.K_plus_1 == 3
    roles = np.array([0, 0, 0, 2, 1])
    b = gouge.analyze(ends=ends, forces=forces, roles=roles)
    assert b.F_c == 1.0 and b["n_gouge_particles"] == 3
    mask = gouge.analyze(ends=ends, forces=forces, top=roles == 1, bottom=roles == 2)
    assert mask.F_c == 1.0


def test_ids_instead_of_indices():
    ends = np.array([[100, BOTTOM], [100, 200], [200, TOP]])
    a = gouge.analyze(ends=ends, forces=[1.0, 2.0, 3.0], particle_ids=[200, 100])
    assert a.F_c == 1.0
    assert list(a.spanning_clusters()[0]) == [100, 200]


def test_a_network_that_never_spans():
    a = gouge.analyze(ends=[[0, BOTTOM], [0, 1]], forces=[1.0, 1.0])
    assert a.F_c is None and a.K_plus_1 is None
    assert a.threshold("1Fc")["F_t"] is None
    assert a.spanning_clusters() == []


def test_equal_forces_enter_together():
    # a ring of four with equal forces: at F_t = 2 every contact is in at once
    ends = np.array([[0, BOTTOM], [0, 1], [1, TOP], [0, 2], [2, 3], [3, TOP]])
    a = gouge.analyze(ends=ends, forces=[2.0] * 6)
    assert a.F_c == 2.0 and a.K_plus_1 == 4


def test_chain_length_and_backbone_inside_the_cluster():
    """Bottom - 0 - 1 - 2 - 3 - top, a second path 0 - 4 - 5 - 3, a branch 1 - 6 - 7 and a
    triangle 2 - 8 - 9 hanging from 2, all at 5 N or more; the wall contacts at 4 N set F_c. K+1
    is all ten particles, the fewest on a bottom-to-top path four (0 1 2 3 or 0 4 5 3), the
    backbone the six on the two paths, the four of the branch and the triangle dangling."""
    ends = np.array([[0, BOTTOM], [3, TOP], [0, 1], [1, 2], [2, 3], [0, 4], [4, 5], [5, 3],
                     [1, 6], [6, 7], [2, 8], [8, 9], [9, 2]])
    forces = np.array([4.0, 4.0] + [5.0] * 11)
    a = gouge.analyze(ends=ends, forces=forces)
    assert (a.F_c, a.K_plus_1) == (4.0, 10)
    assert (a.chain_length, a.backbone, a.dangling) == (4, 6, 4)
    assert a.threshold("1Fc")["spanning"][0]["backbone"] == 6
