//! The collision meshes a URDF names, read from disk for [`RobotModel::from_urdf_str_with_meshes`]
//! (`uvs-core` reads no files): `package://NAME/…` is looked up as `DIR/NAME/…` in the
//! scenario's `robot.package_dirs`, then in the directories of `ROS_PACKAGE_PATH`; `file://…`
//! is an absolute path; anything else is relative to the URDF's directory. STL files (ASCII or
//! binary, through `stl_io`) are read; other formats (DAE, OBJ) are skipped and counted.
//!
//! [`RobotModel::from_urdf_str_with_meshes`]: uvs_core::robot::RobotModel::from_urdf_str_with_meshes

use std::path::{Path, PathBuf};

use nalgebra::Vector3;
use uvs_core::robot::Mesh;

/// Where `filename` (as the URDF writes it) is, or why it is not found.
fn locate(filename: &str, urdf: &Path, package_dirs: &[String]) -> Result<PathBuf, String> {
    if let Some(rest) = filename.strip_prefix("package://") {
        let env = std::env::var("ROS_PACKAGE_PATH").unwrap_or_default();
        let dirs: Vec<PathBuf> = package_dirs
            .iter()
            .map(PathBuf::from)
            .chain(env.split(':').filter(|d| !d.is_empty()).map(PathBuf::from))
            .collect();
        return dirs
            .iter()
            .map(|d| d.join(rest))
            .find(|p| p.is_file())
            .ok_or_else(|| {
                format!(
                    "not found in robot.package_dirs or ROS_PACKAGE_PATH (searched: {})",
                    if dirs.is_empty() {
                        "none given".to_string()
                    } else {
                        dirs.iter()
                            .map(|d| d.display().to_string())
                            .collect::<Vec<_>>()
                            .join(", ")
                    }
                )
            });
    }
    let path = match filename.strip_prefix("file://") {
        Some(abs) => PathBuf::from(abs),
        None => urdf
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .map_or_else(|| PathBuf::from(filename), |d| d.join(filename)),
    };
    if path.is_file() {
        Ok(path)
    } else {
        Err(format!("{}: no such file", path.display()))
    }
}

/// The mesh reader for the URDF at `urdf`: its vertices and triangles for an STL file, `None` for a format
/// uvs does not read, an error naming the path for a file that is not there or does not parse.
pub fn reader<'a>(
    urdf: &'a Path,
    package_dirs: &'a [String],
) -> impl FnMut(&str) -> Result<Option<Mesh>, String> + 'a {
    move |filename: &str| {
        let is_stl = Path::new(filename)
            .extension()
            .and_then(|x| x.to_str())
            .is_some_and(|x| x.eq_ignore_ascii_case("stl"));
        if !is_stl {
            return Ok(None);
        }
        let path = locate(filename, urdf, package_dirs)?;
        let mut file =
            std::fs::File::open(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mesh = stl_io::read_stl(&mut file)
            .map_err(|e| format!("{}: not a readable STL file: {e}", path.display()))?;
        Ok(Some(Mesh {
            vertices: mesh
                .vertices
                .iter()
                .map(|v| Vector3::new(f64::from(v[0]), f64::from(v[1]), f64::from(v[2])))
                .collect(),
            triangles: mesh.faces.iter().map(|f| f.vertices).collect(),
        }))
    }
}
