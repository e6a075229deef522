"""uvs.capsule_distance (uvs-core's own capsule routine, the one its distance query runs) against
closed-form cases and against coal (an independent library, a declared test dependency: a missing
coal is an error, not a skip)."""

import coal
import numpy as np
import pytest

import uvs


def coal_capsule_distance(a0, a1, ra, b0, b1, rb):
    """coal's distance between two capsules given by their axis end points."""

    def obj(p0, p1, r):
        p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
        axis = p1 - p0
        length = np.linalg.norm(axis)
        z = axis / length
        x = np.cross(z, [1.0, 0, 0] if abs(z[0]) < 0.9 else [0, 1.0, 0])
        x /= np.linalg.norm(x)
        R = np.column_stack([x, np.cross(z, x), z])  # coal's capsule lies along its local z
        return coal.CollisionObject(coal.Capsule(r, length), coal.Transform3s(R, (p0 + p1) / 2))

    req, res = coal.DistanceRequest(), coal.DistanceResult()
    d = coal.distance(obj(a0, a1, ra), obj(b0, b1, rb), req, res)
    return d, np.array(res.getNearestPoint1()), np.array(res.getNearestPoint2())


def test_crossed_capsules_closed_form():
    # Axis A along x at z=0, axis B along y at z=h: the closest axis points are (0,0,0), (0,0,h).
    h, ra, rb = 0.5, 0.1, 0.15
    d, pa, pb, n = uvs.capsule_distance([-1, 0, 0], [1, 0, 0], ra, [0, -1, h], [0, 1, h], rb)
    assert d == pytest.approx(h - ra - rb, abs=1e-12)
    np.testing.assert_allclose(pa, [0, 0, ra], atol=1e-12)
    np.testing.assert_allclose(pb, [0, 0, h - rb], atol=1e-12)
    np.testing.assert_allclose(n, [0, 0, -1], atol=1e-12)  # from B towards A
    assert pa.shape == pb.shape == n.shape == (3,) and pa.dtype == np.float64


def test_parallel_and_end_to_end_closed_forms():
    # Parallel axes 0.4 apart with overlapping spans: distance = 0.4 - radii.
    d, *_ = uvs.capsule_distance([0, 0, 0], [1, 0, 0], 0.05, [0.5, 0.4, 0], [2, 0.4, 0], 0.05)
    assert d == pytest.approx(0.3, abs=1e-12)
    # Collinear, end to end with a gap of 0.3 between the end points.
    d, pa, pb, _ = uvs.capsule_distance([0, 0, 0], [1, 0, 0], 0.1, [1.3, 0, 0], [2, 0, 0], 0.05)
    assert d == pytest.approx(0.3 - 0.15, abs=1e-12)
    np.testing.assert_allclose(pa, [1.1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(pb, [1.25, 0, 0], atol=1e-12)


def test_penetration_is_negative():
    # Axes 0.1 apart, radii summing to 0.3: 0.2 deep.
    d, pa, pb, n = uvs.capsule_distance([-1, 0, 0], [1, 0, 0], 0.15, [0, -1, 0.1], [0, 1, 0.1], 0.15)
    assert d == pytest.approx(-0.2, abs=1e-12)
    assert np.dot(pa - pb, n) == pytest.approx(d, abs=1e-12)


def test_matches_coal_on_random_separated_pairs():
    rng = np.random.default_rng(7)
    checked = 0
    worst = 0.0
    for _ in range(300):
        a0, a1, b0, b1 = rng.uniform(-1, 1, size=(4, 3))
        ra, rb = rng.uniform(0.01, 0.2, size=2)
        d, pa, pb, _ = uvs.capsule_distance(a0, a1, ra, b0, b1, rb)
        if d <= 1e-3:
            continue  # coal's penetration depth convention differs; closed forms cover it
        dc, pa_c, pb_c = coal_capsule_distance(a0, a1, ra, b0, b1, rb)
        worst = max(worst, abs(d - dc))
        assert d == pytest.approx(dc, abs=1e-9)
        np.testing.assert_allclose(pa, pa_c, atol=1e-6)
        np.testing.assert_allclose(pb, pb_c, atol=1e-6)
        checked += 1
    assert checked > 150
    print(f"{checked} pairs, largest |uvs - coal| = {worst:.2e} m")


@pytest.mark.parametrize(
    "args, match",
    [
        (([0, 0], [1, 0, 0], 0.1, [0, 0, 1], [1, 0, 1], 0.1), r"a0: expected shape \(3\)"),
        (([0, 0, 0], np.zeros((1, 3)), 0.1, [0, 0, 1], [1, 0, 1], 0.1), r"a1: expected shape \(3\)"),
        (([0, 0, 0], [1, 0, 0], 0.1, [0, 0, np.nan], [1, 0, 1], 0.1), "b0: contains a non-finite"),
        (([0, 0, 0], [1, 0, 0], 0.1, [0, 0, 1], [1, 0, 1, 2], 0.1), r"b1: expected shape \(3\)"),
        (([0, 0, 0], [1, 0, 0], -0.1, [0, 0, 1], [1, 0, 1], 0.1), "ra: expected a finite radius"),
        (([0, 0, 0], [1, 0, 0], 0.1, [0, 0, 1], [1, 0, 1], np.inf), "rb: expected a finite radius"),
    ],
)
def test_bad_input_is_a_value_error(args, match):
    with pytest.raises(ValueError, match=match):
        uvs.capsule_distance(*args)


def test_wrong_types_are_errors_naming_the_argument():
    # numpy's conversion of a string fails with a ValueError; the message names the argument.
    with pytest.raises(ValueError, match="a0"):
        uvs.capsule_distance("abc", [1, 0, 0], 0.1, [0, 0, 1], [1, 0, 1], 0.1)
    with pytest.raises(TypeError):
        uvs.capsule_distance([0, 0, 0], [1, 0, 0], "thick", [0, 0, 1], [1, 0, 1], 0.1)


Q = np.array([0.2, 0.3, 1.5, 0.1, -0.4, 0.3])


def test_robot_capsules_move_with_the_links():
    robot = uvs.RobotModel.tx90()
    caps = robot.capsules(Q)
    assert caps and all(name in robot.link_names for name, *_ in caps)
    name, a, b, r = caps[-1]
    assert a.shape == b.shape == (3,) and r > 0
    # The capsules are rigid with their links: each one's axis length does not depend on q.
    lengths = [np.linalg.norm(b - a) for _, a, b, _ in caps]
    lengths0 = [np.linalg.norm(b - a) for _, a, b, _ in robot.capsules(np.zeros(6))]
    np.testing.assert_allclose(lengths, lengths0, atol=1e-12)
    assert not np.allclose(robot.capsules(np.zeros(6))[-1][1], a)


def test_distances_to_a_capsule_match_capsule_distance_and_coal():
    robot = uvs.RobotModel.tx90()
    flange = robot.fk(Q)[:3, 3]
    pole = (flange + [0.15, -0.3, -0.4], flange + [0.15, 0.3, 0.4], 0.05)
    influence = 0.3
    pairs = robot.distances(Q, capsules=[pole], influence=influence, self_collision=False)
    got = sorted(p["distance"] for p in pairs if p["other"] == ("capsule", 0))
    expected = []
    for _, a, b, r in robot.capsules(Q):
        d = uvs.capsule_distance(a, b, r, *pole)[0]
        if d <= influence:
            expected.append(d)
            if d > 1e-3:
                assert d == pytest.approx(coal_capsule_distance(a, b, r, *pole)[0], abs=1e-9)
    assert len(expected) >= 2
    np.testing.assert_allclose(got, sorted(expected), atol=1e-12)
    for p in pairs:
        # p_robot - p_other is the distance along the normal (from the pole towards the robot).
        assert np.dot(p["p_robot"] - p["p_other"], p["normal"]) == pytest.approx(p["distance"], abs=1e-9)


def test_distances_to_the_table_are_the_closed_form():
    robot = uvs.RobotModel.tx90()
    h, influence = 0.2, 0.5
    pairs = robot.distances(Q, table_height=h, influence=influence, self_collision=False)
    got = sorted(p["distance"] for p in pairs)
    # The base and the shoulder stand on the table: never reported.
    standing = set(robot.link_names[:2])
    assert standing == {"base_link", "link_1"} and {p["link"] for p in pairs}.isdisjoint(standing)
    closed = sorted(min(a[2], b[2]) - r - h for link, a, b, r in robot.capsules(Q)
                    if link not in standing)
    np.testing.assert_allclose(got, [d for d in closed if d <= influence], atol=1e-12)
    assert all(p["other"] == ("table", 0) for p in pairs)
    np.testing.assert_allclose(pairs[0]["normal"], [0, 0, 1])


def test_distances_to_a_box_match_coal():
    robot = uvs.RobotModel.tx90()
    flange = robot.fk(Q)[:3, 3]
    base_T_box = np.eye(4)
    c, s_ = np.cos(0.4), np.sin(0.4)
    base_T_box[:3, :3] = [[c, -s_, 0], [s_, c, 0], [0, 0, 1]]
    base_T_box[:3, 3] = flange + [0.0, 0.0, -0.35]
    half = np.array([0.2, 0.15, 0.05])
    pairs = robot.distances(Q, boxes=[(base_T_box, half)], influence=0.3, self_collision=False)
    assert pairs
    box = coal.CollisionObject(coal.Box(*(2 * half)), coal.Transform3s(base_T_box[:3, :3], base_T_box[:3, 3]))
    caps = {name: [] for name, *_ in robot.capsules(Q)}
    for name, a, b, r in robot.capsules(Q):
        caps[name].append((a, b, r))
    for p in pairs:
        assert p["other"] == ("box", 0)
        candidates = []
        for a, b, r in caps[p["link"]]:
            axis = b - a
            z = axis / np.linalg.norm(axis)
            x = np.cross(z, [1.0, 0, 0] if abs(z[0]) < 0.9 else [0, 1.0, 0])
            x /= np.linalg.norm(x)
            R = np.column_stack([x, np.cross(z, x), z])
            cap = coal.CollisionObject(coal.Capsule(r, np.linalg.norm(axis)), coal.Transform3s(R, (a + b) / 2))
            candidates.append(coal.distance(cap, box, coal.DistanceRequest(), coal.DistanceResult()))
        assert min(abs(p["distance"] - d) for d in candidates) < 1e-6


def test_distances_bad_input():
    robot = uvs.RobotModel.tx90()
    with pytest.raises(ValueError, match=r"q: expected shape \(6\)"):
        robot.distances(np.zeros(5))
    with pytest.raises(ValueError, match=r"capsules\[0\]\.b: expected shape \(3\)"):
        robot.distances(Q, capsules=[([0, 0, 1], [0, 1], 0.1)])
    with pytest.raises(ValueError, match=r"capsules\[0\]\.radius"):
        robot.distances(Q, capsules=[([0, 0, 1], [0, 1, 1], -0.1)])
    with pytest.raises(ValueError, match=r"boxes\[0\]\.base_T_box: not a rigid transform"):
        robot.distances(Q, boxes=[(2 * np.eye(4), [0.1, 0.1, 0.1])])
    with pytest.raises(ValueError, match="half extents"):
        robot.distances(Q, boxes=[(np.eye(4), [0.1, 0.0, 0.1])])
    with pytest.raises(ValueError, match="table_height"):
        robot.distances(Q, table_height=np.nan)
    with pytest.raises(ValueError, match="influence_m"):
        robot.distances(Q, influence=0.0)
    with pytest.raises(ValueError, match="capsules"):
        robot.distances(Q, capsules=[([0, 0, 1], [0, 1, 1])])  # no radius
