"""uvs.capsule_distance against closed-form cases and against coal (an independent library)."""

import numpy as np
import pytest

import uvs

coal = pytest.importorskip("coal")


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
