//! The operation library: the conic model of each operation type (thesis §4.4.1).

use serde::Deserialize;

use super::error::TaskError;
use super::operation::{
    DEFAULT_PRIMITIVES, MAX_PRIMITIVES, MIN_PRIMITIVES, OperationModel, OperationType,
};

/// Default models per operation type, as measured in thesis §4.4.1 (Fig. 4.7).
///
/// [`OperationType::Custom`] never has a library model: custom operations carry theirs inline.
#[derive(Debug, Clone, PartialEq)]
pub struct OperationLibrary {
    default_primitives: usize,
    /// Indexed by [`OperationType::code`]; the custom slot stays `None`.
    models: [Option<OperationModel>; 5],
}

impl OperationLibrary {
    /// The thesis' models (thesis §4.4.1, `nF` = 4 from §4.4.2):
    /// cutting fz 45, fx 4, fy 6 N; drilling fz 19, fx 6, fy 6 N, tz 0 (the thesis neglects the drill
    /// torque); puncturing fz 16, fx 2, fy 2 N. Inserting is NOT measured in the thesis: fz 20, fx 3,
    /// fy 3 N is an engineering estimate (a peg or leg pushed by hand into a pre-drilled hole in foam,
    /// slightly harder than drilling the hole and with puncturing-like lateral deviations).
    pub fn thesis() -> Self {
        let model = |fz, fx, fy| Some(OperationModel::new(fz, fx, fy));
        Self {
            default_primitives: DEFAULT_PRIMITIVES,
            models: [
                model(45.0, 4.0, 6.0),
                model(19.0, 6.0, 6.0),
                model(16.0, 2.0, 2.0),
                model(20.0, 3.0, 3.0),
                None,
            ],
        }
    }

    /// Parses and validates a library such as `config/operations.yaml`.
    ///
    /// Entries may omit `tz` (0) and `n_primitives` (the file's `default_primitives`, itself 4 when
    /// omitted). Unknown keys, a `custom` entry and invalid models are errors naming the field.
    pub fn from_yaml_str(text: &str) -> Result<Self, TaskError> {
        let file: LibraryFile =
            serde_norway::from_str(text).map_err(|e| TaskError::from_yaml(&e))?;
        file.into_library()
    }

    /// The library model of `kind`; `None` for custom operations or a type the library lacks.
    pub fn model(&self, kind: OperationType) -> Option<&OperationModel> {
        self.models[usize::from(kind.code())].as_ref()
    }

    /// The default number of primitive forces `nF` of this library (thesis §4.4.2).
    pub fn default_primitives(&self) -> usize {
        self.default_primitives
    }

    /// The operation types that have a model, with their models, in code order.
    pub fn models(&self) -> impl Iterator<Item = (OperationType, &OperationModel)> {
        OperationType::ALL
            .into_iter()
            .filter_map(|kind| self.model(kind).map(|m| (kind, m)))
    }
}

impl OperationLibrary {
    /// The library with `kind`'s model replaced by `model`, checked as a library file's entry
    /// would be (thesis §4.1.2: `fz > 0`, `fx, fy >= 0`, `3 <= nF <= 64`). Custom operations
    /// have no library model: asking for one is an error.
    pub fn with_model(
        &self,
        kind: OperationType,
        model: OperationModel,
    ) -> Result<Self, TaskError> {
        if kind == OperationType::Custom {
            return Err(TaskError::MissingModel {
                field: "kind".to_owned(),
                kind,
            });
        }
        model.validate()?;
        let mut library = self.clone();
        library.models[usize::from(kind.code())] = Some(model);
        Ok(library)
    }

    /// The library as the YAML [`Self::from_yaml_str`] reads, every model with its `nF`.
    pub fn to_yaml_string(&self) -> String {
        let mut text = format!(
            "default_primitives: {}\n\nmodels:\n",
            self.default_primitives
        );
        for (kind, m) in self.models() {
            text.push_str(&format!(
                "  {}:\n    fz: {:?}\n    fx: {:?}\n    fy: {:?}\n    tz: {:?}\n    n_primitives: {}\n",
                kind.name(),
                m.fz,
                m.fx,
                m.fy,
                m.tz,
                m.n_primitives
            ));
        }
        text
    }
}

impl Default for OperationLibrary {
    /// The thesis library, [`OperationLibrary::thesis`].
    fn default() -> Self {
        Self::thesis()
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LibraryFile {
    #[serde(default = "default_primitive_count")]
    default_primitives: usize,
    models: LibraryModels,
}

fn default_primitive_count() -> usize {
    DEFAULT_PRIMITIVES
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LibraryModels {
    cutting: Option<LibraryEntry>,
    drilling: Option<LibraryEntry>,
    puncturing: Option<LibraryEntry>,
    inserting: Option<LibraryEntry>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LibraryEntry {
    fz: f64,
    fx: f64,
    fy: f64,
    #[serde(default)]
    tz: f64,
    n_primitives: Option<usize>,
}

impl LibraryFile {
    fn into_library(self) -> Result<OperationLibrary, TaskError> {
        let n = self.default_primitives;
        if !(MIN_PRIMITIVES..=MAX_PRIMITIVES).contains(&n) {
            return Err(TaskError::BadModel {
                field: "default_primitives".to_owned(),
                value: n as f64,
                requirement: format!("{MIN_PRIMITIVES} <= default_primitives <= {MAX_PRIMITIVES}"),
            });
        }
        let m = self.models;
        let entries = [m.cutting, m.drilling, m.puncturing, m.inserting];
        let mut models = [None; 5];
        for (kind, entry) in OperationType::ALL.into_iter().zip(entries) {
            models[usize::from(kind.code())] = entry.map(|e| e.into_model(kind, n)).transpose()?;
        }
        Ok(OperationLibrary {
            default_primitives: n,
            models,
        })
    }
}

impl LibraryEntry {
    fn into_model(
        self,
        kind: OperationType,
        default_primitives: usize,
    ) -> Result<OperationModel, TaskError> {
        let n_primitives = self.n_primitives.unwrap_or(default_primitives);
        let model = OperationModel {
            fz: self.fz,
            fx: self.fx,
            fy: self.fy,
            tz: self.tz,
            n_primitives,
        };
        model
            .validate()
            .map_err(|e| e.within(&format!("models.{kind}")))?;
        Ok(model)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::TaskErrorKind;

    const CONFIG: &str = include_str!("../../../../config/operations.yaml");

    #[test]
    fn edited_library_reads_back_from_its_yaml() {
        let model = OperationModel {
            n_primitives: 6,
            ..OperationModel::new(30.0, 1.5, 2.5)
        };
        let edited = OperationLibrary::thesis()
            .with_model(OperationType::Drilling, model)
            .unwrap();
        assert_eq!(edited.model(OperationType::Drilling), Some(&model));
        let text = edited.to_yaml_string();
        assert_eq!(OperationLibrary::from_yaml_str(&text), Ok(edited));
    }

    #[test]
    fn edits_are_checked() {
        let library = OperationLibrary::thesis();
        let bad = OperationModel::new(-1.0, 1.0, 1.0);
        let error = library.with_model(OperationType::Cutting, bad).unwrap_err();
        assert_eq!(error.kind(), TaskErrorKind::BadModel);
        let custom = library.with_model(OperationType::Custom, OperationModel::new(1.0, 0.0, 0.0));
        assert_eq!(custom.unwrap_err().kind(), TaskErrorKind::MissingModel);
    }

    #[test]
    fn config_file_equals_thesis_library() {
        assert_eq!(
            OperationLibrary::from_yaml_str(CONFIG),
            Ok(OperationLibrary::thesis())
        );
    }

    #[test]
    fn thesis_library_has_no_custom_model() {
        let library = OperationLibrary::thesis();
        assert!(library.model(OperationType::Custom).is_none());
        assert_eq!(library.models().count(), 4);
    }

    #[test]
    fn thesis_cutting_model_is_45_4_6() {
        let cutting = OperationLibrary::thesis()
            .model(OperationType::Cutting)
            .copied();
        assert_eq!(cutting, Some(OperationModel::new(45.0, 4.0, 6.0)));
    }

    #[test]
    fn every_thesis_model_is_valid() {
        for (_, model) in OperationLibrary::thesis().models() {
            assert_eq!(model.validate(), Ok(()));
        }
    }

    #[test]
    fn entries_inherit_the_default_primitive_count() {
        let library = OperationLibrary::from_yaml_str(
            "default_primitives: 8\nmodels:\n  cutting: {fz: 1, fx: 0, fy: 0}\n",
        )
        .unwrap();
        assert_eq!(
            library
                .model(OperationType::Cutting)
                .map(|m| m.n_primitives),
            Some(8)
        );
        assert_eq!(library.model(OperationType::Drilling), None);
    }

    #[test]
    fn unknown_key_names_its_path() {
        let error =
            OperationLibrary::from_yaml_str("models:\n  cutting: {fz: 1, fx: 0, fy: 0, fq: 2}\n")
                .unwrap_err();
        assert_eq!(
            (error.kind(), error.field()),
            (TaskErrorKind::Parse, "models.cutting.fq")
        );
    }

    #[test]
    fn custom_entry_is_rejected() {
        let error = OperationLibrary::from_yaml_str("models:\n  custom: {fz: 1, fx: 0, fy: 0}\n")
            .unwrap_err();
        assert_eq!(
            (error.kind(), error.field()),
            (TaskErrorKind::Parse, "models.custom")
        );
    }

    #[test]
    fn invalid_model_names_its_path() {
        let error =
            OperationLibrary::from_yaml_str("models:\n  drilling: {fz: -1, fx: 0, fy: 0}\n")
                .unwrap_err();
        assert_eq!(
            (error.kind(), error.field()),
            (TaskErrorKind::BadModel, "models.drilling.fz")
        );
    }

    #[test]
    fn default_primitives_below_three_is_rejected() {
        let error =
            OperationLibrary::from_yaml_str("default_primitives: 2\nmodels: {}\n").unwrap_err();
        assert_eq!(error.field(), "default_primitives");
    }

    #[test]
    fn malformed_yaml_is_a_parse_error() {
        let error = OperationLibrary::from_yaml_str("models: [").unwrap_err();
        assert_eq!(error.kind(), TaskErrorKind::Parse);
    }
}
