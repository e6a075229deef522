//! `uvs.detect_markers` and `uvs.StereoRig.from_file`: uvs-vision from Python.

use numpy::ndarray::{Array1, Array3};
use numpy::{IntoPyArray, PyArray1, PyArray3, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use uvs_vision::opencv::core::{Mat, Vec3b};
use uvs_vision::{DetectorSettings, MarkerDetector, VisionError};

/// The ids and corners of one detection call.
type Detected<'py> = (Bound<'py, PyArray1<i64>>, Bound<'py, PyArray3<f64>>);

fn value_error(e: VisionError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// ArUco markers in `image`: `(ids, corners)`, `ids` an int array (N,) sorted, `corners` a
/// float64 array (N, 4, 2) of raw pixels in OpenCV's corner order (top-left, top-right,
/// bottom-right, bottom-left of the printed square; pixel centres at integers). `image`: a numpy
/// uint8 array (H, W) grey or (H, W, 3) BGR. `dictionary`: an OpenCV dictionary name
/// (`"DICT_4X4_50"`, `"DICT_ARUCO_ORIGINAL"`, …). Sub-pixel corner refinement is on; the other
/// detector parameters are OpenCV's defaults. Runs with the GIL released.
///
/// Raises `ValueError` naming the argument for a wrong dtype or shape, an empty image or an
/// unknown dictionary.
#[pyfunction]
#[pyo3(signature = (image, dictionary="DICT_4X4_50"))]
pub fn detect_markers<'py>(
    py: Python<'py>,
    image: &Bound<'py, PyAny>,
    dictionary: &str,
) -> PyResult<Detected<'py>> {
    let array: PyReadonlyArrayDyn<'py, u8> = image.extract().map_err(|_| {
        let dtype = image
            .getattr("dtype")
            .map(|d| d.to_string())
            .unwrap_or_else(|_| image.get_type().to_string());
        PyValueError::new_err(format!("image: expected a numpy uint8 array, got {dtype}"))
    })?;
    let shape = array.shape().to_vec();
    let channels = match shape.as_slice() {
        [h, w] if *h > 0 && *w > 0 => 1,
        [h, w, 3] if *h > 0 && *w > 0 => 3,
        _ => {
            return Err(PyValueError::new_err(format!(
                "image: expected shape (H, W) grey or (H, W, 3) BGR, got {shape:?}"
            )));
        }
    };
    let (h, w) = (shape[0], shape[1]);
    let (Ok(rows), Ok(cols)) = (i32::try_from(h), i32::try_from(w)) else {
        return Err(PyValueError::new_err(format!(
            "image: {h} × {w} px is too large"
        )));
    };
    // A contiguous copy (numpy arrays may be strided); the pixels then cross the GIL-free part.
    let pixels: Vec<u8> = array.as_array().iter().copied().collect();
    let mut detector =
        MarkerDetector::new(dictionary, DetectorSettings::default()).map_err(|e| match e {
            VisionError::UnknownDictionary { .. } => {
                PyValueError::new_err(format!("dictionary: {e}"))
            }
            other => value_error(other),
        })?;
    let found = py
        .detach(|| -> Result<_, VisionError> {
            let found = if channels == 1 {
                let mat = Mat::new_rows_cols_with_data(rows, cols, &pixels)?;
                detector.detect(&mat)?
            } else {
                let bgr: Vec<Vec3b> = pixels
                    .chunks_exact(3)
                    .map(|p| Vec3b::from([p[0], p[1], p[2]]))
                    .collect();
                let mat = Mat::new_rows_cols_with_data(rows, cols, &bgr)?;
                detector.detect(&mat)?
            };
            Ok(found)
        })
        .map_err(value_error)?;
    let ids = Array1::from_iter(found.iter().map(|d| i64::from(d.id)));
    let corners = Array3::from_shape_fn((found.len(), 4, 2), |(i, k, c)| {
        let p = found[i].corners[k];
        if c == 0 { p.x } else { p.y }
    });
    Ok((ids.into_pyarray(py), corners.into_pyarray(py)))
}

/// Read a `RIG.toml` (as `uvs-cli calibrate-rig` writes it).
pub(crate) fn rig_from_file(path: std::path::PathBuf) -> PyResult<uvs_core::stereo::StereoRig> {
    let file = uvs_vision::rig_file::RigFile::load(&path).map_err(|e| match e {
        uvs_vision::rig_file::RigFileError::Io { .. } => {
            pyo3::exceptions::PyOSError::new_err(e.to_string())
        }
        other => PyValueError::new_err(other.to_string()),
    })?;
    file.rig(&path.display().to_string())
        .map_err(|e| PyValueError::new_err(e.to_string()))
}
