"""uvs.detect_markers against OpenCV's own ArUco detector from PyPI (cv2 5.x, an independent build
of another version) on the same images, and uvs.StereoRig.from_file."""

import cv2
import numpy as np
import pytest

import uvs


def scene(seed, n=4, size=(480, 640)):
    """Markers of DICT_4X4_50 drawn by cv2 and warped onto a textured background with blur and
    noise; returns the image and the true outer corners of each black square."""
    rng = np.random.default_rng(seed)
    h, w = size
    img = np.full((h, w), 140, np.uint8)
    for _ in range(12):
        x, y = rng.integers(0, w), rng.integers(0, h)
        cv2.rectangle(img, (int(x), int(y)), (int(x + rng.integers(20, 160)), int(y + rng.integers(20, 120))),
                      int(rng.integers(40, 200)), -1)
    img = cv2.GaussianBlur(img, (0, 0), 2.0)
    d = cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50)
    truth = {}
    for k in range(n):
        marker_id = int(rng.integers(0, 50))
        while marker_id in truth:
            marker_id = int(rng.integers(0, 50))
        pattern = cv2.aruco.generateImageMarker(d, marker_id, 240, borderBits=1)
        tex = cv2.copyMakeBorder(pattern, 80, 80, 80, 80, cv2.BORDER_CONSTANT, value=255)
        side = rng.uniform(40, 110)
        cx, cy = (k + 0.5) * w / n, rng.uniform(side, h - side)
        angle = rng.uniform(0, 2 * np.pi)
        squash = rng.uniform(0.6, 1.0)
        R = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
        S = np.diag([1.0, squash])
        corners = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], float) * side / 2
        outer = (R @ S @ (corners * 400 / 240).T).T + [cx, cy]
        src = np.array([[-0.5, -0.5], [399.5, -0.5], [399.5, 399.5], [-0.5, 399.5]], np.float32)
        H = cv2.getPerspectiveTransform(src, outer.astype(np.float32))
        warped = cv2.warpPerspective(tex, H, (w, h), flags=cv2.INTER_LINEAR, borderValue=0)
        cover = cv2.warpPerspective(np.full_like(tex, 255), H, (w, h), flags=cv2.INTER_LINEAR)
        m = cover.astype(float) / 255
        img = (img * (1 - m) + warped * (m > 0)).astype(np.uint8)
        inner = np.array([[79.5, 79.5], [319.5, 79.5], [319.5, 319.5], [79.5, 319.5]], np.float32)
        truth[marker_id] = cv2.perspectiveTransform(inner[None], H)[0]
    img = cv2.GaussianBlur(img, (0, 0), 0.7)
    img = np.clip(img + rng.normal(0, 2.0, img.shape), 0, 255).astype(np.uint8)
    return img, truth


def opencv_detect(img):
    p = cv2.aruco.DetectorParameters()
    p.cornerRefinementMethod = cv2.aruco.CORNER_REFINE_SUBPIX
    p.cornerRefinementWinSize = 3
    p.cornerRefinementMinAccuracy = 0.01
    det = cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50), p)
    corners, ids, _ = det.detectMarkers(img)
    if ids is None:
        return {}
    return {int(i): c[0] for i, c in zip(ids.ravel(), corners)}


def test_detections_match_opencv_and_the_truth():
    diffs, errors, errors_cv = [], [], []
    for seed in range(12):
        img, truth = scene(seed)
        ids, corners = uvs.detect_markers(img, "DICT_4X4_50")
        assert ids.dtype.kind == "i" and corners.dtype == np.float64
        assert corners.shape == (len(ids), 4, 2) and list(ids) == sorted(ids)
        theirs = opencv_detect(img)
        assert set(ids.tolist()) == set(theirs) == set(truth), (seed, ids, theirs.keys())
        for i, c in zip(ids, corners):
            diffs.extend(np.linalg.norm(c - theirs[int(i)], axis=1))
            errors.extend(np.linalg.norm(c - truth[int(i)], axis=1))
            errors_cv.extend(np.linalg.norm(theirs[int(i)] - truth[int(i)], axis=1))
    rms = lambda v: float(np.sqrt(np.mean(np.square(v))))
    print(f"uvs vs cv2 {cv2.__version__}: corner difference RMS {rms(diffs):.3f} px, max {max(diffs):.3f}; "
          f"against the truth: uvs {rms(errors):.3f} px, cv2 {rms(errors_cv):.3f} px")
    # Two OpenCV versions (Debian's 4.6 in uvs, PyPI's 5.x here) refine the same corners, and
    # are as far from this scene's truth as each other (its drawing: a cv2 warp of a pattern
    # with a 1.5 px quiet zone cut hard at the edge, blurred after).
    assert rms(diffs) < 0.1 and max(diffs) < 0.5
    assert rms(errors) < 0.5 and abs(rms(errors) - rms(errors_cv)) < 0.05


def test_bgr_strided_and_empty_images():
    img, truth = scene(3)
    ids, corners = uvs.detect_markers(img)
    bgr = np.dstack([img, img, img])
    ids_bgr, corners_bgr = uvs.detect_markers(bgr)
    np.testing.assert_array_equal(ids, ids_bgr)
    np.testing.assert_allclose(corners, corners_bgr, atol=1e-4)
    # A strided view (every pixel of a twice-as-wide array) is copied, not misread.
    wide = np.zeros((img.shape[0], img.shape[1] * 2), np.uint8)
    wide[:, ::2] = img
    ids_s, corners_s = uvs.detect_markers(wide[:, ::2])
    np.testing.assert_array_equal(ids, ids_s)
    np.testing.assert_allclose(corners, corners_s, atol=1e-4)
    ids0, corners0 = uvs.detect_markers(np.full((100, 120), 128, np.uint8))
    assert ids0.shape == (0,) and corners0.shape == (0, 4, 2)


@pytest.mark.parametrize("image,dictionary,match", [
    (np.zeros((10, 10), np.float32), "DICT_4X4_50", "image: expected a numpy uint8"),
    (np.zeros((10, 10, 4), np.uint8), "DICT_4X4_50", r"image: expected shape \(H, W\)"),
    (np.zeros((0, 10), np.uint8), "DICT_4X4_50", "image: expected shape"),
    ([[1, 2], [3, 4]], "DICT_4X4_50", "image: expected a numpy uint8"),
    (np.zeros((10, 10), np.uint8), "DICT_9X9_7", "dictionary: unknown ArUco dictionary"),
])
def test_bad_input_is_a_value_error(image, dictionary, match):
    with pytest.raises(ValueError, match=match):
        uvs.detect_markers(image, dictionary)


RIG = """
width_px = 640
height_px = 480

[left]
K = [[554.0, 0.0, 321.5], [0.0, 553.0, 239.0], [0.0, 0.0, 1.0]]
distortion = [-0.1, 0.02, 0.0, 0.0, 0.0]

[right]
K = [[556.0, 0.0, 318.0], [0.0, 555.0, 241.0], [0.0, 0.0, 1.0]]

[stereo]
R_lr = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
t_lr_m = [-0.2, 0.0, 0.0]
"""


def test_stereo_rig_from_file(tmp_path):
    path = tmp_path / "rig.toml"
    path.write_text(RIG)
    rig = uvs.StereoRig.from_file(path)
    assert rig.baseline == pytest.approx(0.2)
    # The left camera's distortion is applied (OpenCV's model, checked with cv2).
    p = np.array([[0.3, -0.2, 1.5]])
    left, _ = rig.project(p)
    K = np.array([[554.0, 0, 321.5], [0, 553.0, 239.0], [0, 0, 1]])
    expected, _ = cv2.projectPoints(p, np.zeros(3), np.zeros(3), K, np.array([-0.1, 0.02, 0, 0, 0]))
    np.testing.assert_allclose(left, expected.reshape(1, 2), atol=1e-9)
    with pytest.raises(OSError):
        uvs.StereoRig.from_file(tmp_path / "missing.toml")
    path.write_text(RIG.replace("t_lr_m = [-0.2, 0.0, 0.0]", "t_lr_m = [0.0, 0.0, 0.0]"))
    with pytest.raises(ValueError, match="stereo.t_lr_m"):
        uvs.StereoRig.from_file(str(path))
    path.write_text(RIG.replace("[stereo]", "[stereo]\nextra = 1"))
    with pytest.raises(ValueError, match="extra"):
        uvs.StereoRig.from_file(path)
