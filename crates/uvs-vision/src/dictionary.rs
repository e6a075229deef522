//! ArUco dictionaries by their OpenCV names (`DICT_4X4_50`, `DICT_ARUCO_ORIGINAL`, …).

use opencv::aruco::{self, PREDEFINED_DICTIONARY_NAME as Name};
use opencv::core::Ptr;

use crate::VisionError;

/// Every predefined dictionary of OpenCV 4.6's aruco module, by its OpenCV name.
const DICTIONARIES: [(&str, Name); 21] = [
    ("DICT_4X4_50", Name::DICT_4X4_50),
    ("DICT_4X4_100", Name::DICT_4X4_100),
    ("DICT_4X4_250", Name::DICT_4X4_250),
    ("DICT_4X4_1000", Name::DICT_4X4_1000),
    ("DICT_5X5_50", Name::DICT_5X5_50),
    ("DICT_5X5_100", Name::DICT_5X5_100),
    ("DICT_5X5_250", Name::DICT_5X5_250),
    ("DICT_5X5_1000", Name::DICT_5X5_1000),
    ("DICT_6X6_50", Name::DICT_6X6_50),
    ("DICT_6X6_100", Name::DICT_6X6_100),
    ("DICT_6X6_250", Name::DICT_6X6_250),
    ("DICT_6X6_1000", Name::DICT_6X6_1000),
    ("DICT_7X7_50", Name::DICT_7X7_50),
    ("DICT_7X7_100", Name::DICT_7X7_100),
    ("DICT_7X7_250", Name::DICT_7X7_250),
    ("DICT_7X7_1000", Name::DICT_7X7_1000),
    ("DICT_ARUCO_ORIGINAL", Name::DICT_ARUCO_ORIGINAL),
    ("DICT_APRILTAG_16h5", Name::DICT_APRILTAG_16h5),
    ("DICT_APRILTAG_25h9", Name::DICT_APRILTAG_25h9),
    ("DICT_APRILTAG_36h10", Name::DICT_APRILTAG_36h10),
    ("DICT_APRILTAG_36h11", Name::DICT_APRILTAG_36h11),
];

/// The OpenCV names of the predefined dictionaries.
pub fn dictionary_names() -> impl Iterator<Item = &'static str> {
    DICTIONARIES.iter().map(|(n, _)| *n)
}

/// An ArUco dictionary: its name and OpenCV's object.
pub struct Dictionary {
    name: &'static str,
    markers: usize,
    bits: usize,
    inner: Ptr<aruco::Dictionary>,
}

impl std::fmt::Debug for Dictionary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Dictionary")
            .field("name", &self.name)
            .field("markers", &self.markers)
            .field("bits", &self.bits)
            .finish()
    }
}

impl Dictionary {
    /// The predefined dictionary of this OpenCV name (case as OpenCV writes it).
    ///
    /// # Errors
    /// [`VisionError::UnknownDictionary`] listing the names there are.
    pub fn by_name(name: &str) -> Result<Self, VisionError> {
        let Some((known, id)) = DICTIONARIES.iter().find(|(n, _)| *n == name) else {
            return Err(VisionError::UnknownDictionary {
                name: name.to_string(),
                known: dictionary_names().collect::<Vec<_>>().join(", "),
            });
        };
        let inner = aruco::get_predefined_dictionary(*id)?;
        use opencv::prelude::{DictionaryTraitConst, MatTraitConst};
        let markers = usize::try_from(inner.bytes_list().rows()).unwrap_or(0);
        let bits = usize::try_from(inner.marker_size()).unwrap_or(0);
        Ok(Self {
            name: known,
            markers,
            bits,
            inner,
        })
    }

    /// The OpenCV name.
    pub fn name(&self) -> &'static str {
        self.name
    }

    /// Number of markers (ids `0..markers`).
    pub fn len(&self) -> usize {
        self.markers
    }

    /// Whether the dictionary has no marker (never, for a predefined one).
    pub fn is_empty(&self) -> bool {
        self.markers == 0
    }

    /// Bits per side of a marker (4 for `DICT_4X4_*`), without the black border.
    pub fn bits(&self) -> usize {
        self.bits
    }

    /// Whether `id` names a marker of this dictionary.
    pub fn contains(&self, id: i32) -> bool {
        usize::try_from(id).is_ok_and(|i| i < self.markers)
    }

    /// OpenCV's dictionary object.
    pub fn opencv(&self) -> &Ptr<aruco::Dictionary> {
        &self.inner
    }
}
