"""Arms other than the TX90 through the CLI: example-robot-data's UR5 (STL collision meshes found
through `robot.package_dirs`) and Panda (`panda_collision.urdf`, primitives), each running the
built-in `track` and `human-avoid` scripts with real distances and every safety bound met.

The arm-specific settings are derived from each model (no TX90 joint named, a margin on the
tip Jacobian's smallest singular value instead): the Panda, redundant, must pass its joints 3
and 5 through zero, where the TX90's elbow and wrist margins would hold it away.
"""

import glob
import json
import re
import site
import sys
from pathlib import Path

import pytest
from mcap.reader import make_reader

from test_cli import BIN, ROOT, cli

SINGULAR_SECURITY = 0.04  # SingularMargin::default().security


def robots_share():
    """The `share` directory of the example-robot-data wheel (a cmeel package)."""
    dirs = site.getsitepackages() + [site.getusersitepackages()] + sys.path
    for d in dirs:
        hits = glob.glob(str(Path(d) / "cmeel.prefix" / "share" / "example-robot-data"))
        if hits:
            return Path(hits[0]).parent
    pytest.fail("example-robot-data is not installed (tests/python/requirements.txt has it)")


SHARE = robots_share()
ROBOTS = SHARE / "example-robot-data" / "robots"
# The flange pointing down at about (0.5, 0.1, 0.4) m, found with Pinocchio's IK.
ARMS = {
    "ur5": f"""[robot]
urdf = "{ROBOTS}/ur_description/urdf/ur5_robot.urdf"
tip = "tool0"
package_dirs = ["{SHARE}"]
q0_deg = [-1.1, -88.3, 93.0, -94.6, -90.0, -91.1]
""",
    "panda": f"""[robot]
urdf = "{ROBOTS}/panda_description/urdf/panda_collision.urdf"
tip = "panda_hand"
q0_deg = [4.4, -4.5, 6.8, -128.6, 0.6, 124.2, 55.8]
""",
}


def scenario(tmp_path, arm, script):
    """The built-in script with the arm's `[robot]` table (after the top-level keys)."""
    text = (ROOT / "data" / "scenarios" / f"{script}.toml").read_text()
    head, sep, tables = text.partition("\n[")
    head = re.sub(r'^name = ".*"$', f'name = "{arm}-{script}"', head, flags=re.M)
    path = tmp_path / f"{arm}-{script}.toml"
    path.write_text(head + "\n" + ARMS[arm] + sep + tables)
    return path


def test_check_counts_real_collision_geometry(tmp_path):
    for arm, meshes in (("ur5", True), ("panda", False)):
        p = cli("check", scenario(tmp_path, arm, "track"))
        assert p.returncode == 0, p.stderr
        m = re.search(r"(\d+) collision capsules \((\d+) fitted to meshes, (\d+) meshes skipped\)",
                      p.stdout)
        assert m, p.stdout
        capsules, fitted, skipped = map(int, m.groups())
        assert capsules > 0, p.stdout
        assert (fitted > 0) == meshes and skipped == 0, p.stdout


@pytest.mark.parametrize("arm", ["ur5", "panda"])
@pytest.mark.parametrize("script", ["track", "human-avoid"])
def test_the_scripts_run_safely_on_another_arm(tmp_path, arm, script):
    out = tmp_path / "run"
    log = arm == "panda" and script == "track"
    args = ["simulate", "--scenario", scenario(tmp_path, arm, script), "--out", out, "--quiet"]
    p = cli(*args, *([] if log else ["--no-log"]), timeout=600)
    s = json.loads((out / "summary.json").read_text())
    safety = s["safety"]
    # The exit code is the verdict: 0 only with every bound met.
    assert p.returncode == 0, (p.stderr, safety)
    assert safety["contacts"] == 0 and safety["joint_limit_violations"] == 0, safety
    assert safety["max_joint_speed_ratio"] <= 1.0, safety
    assert safety["min_table_clearance_m"] >= 0.0 and safety["min_self_distance_m"] >= 0.0, safety
    # Distances were computed: a person, the table and the arm's own links all had values.
    assert safety["min_human_distance_m"] >= 0.10, safety
    assert safety["min_self_distance_m"] < 1.0, safety
    # The singular-value margin held (on the true arm, which lags its command by a few
    # milliradians: measured 0.039 at the least); no TX90 joint was named.
    assert safety["min_singular_value"] >= SINGULAR_SECURITY - 0.005, safety
    assert safety["min_abs_named_joint_rad"] == {}, safety
    assert s["calibration"]["count"] >= 1, s["calibration"]
    if log:
        # The redundant Panda is not held away from q3 = 0 or q5 = 0 (its home has both).
        q = []
        with open(out / "run.mcap", "rb") as f:
            for _, _, msg in make_reader(f).iter_messages(topics=["/uvs/tick"]):
                q.append(json.loads(msg.data)["q"])
        assert len(q) == s["ticks"]
        for j in (2, 4):
            closest = min(abs(row[j]) for row in q)
            assert closest < 0.05, f"|q{j + 1}| stayed above {closest:.3f} rad"
