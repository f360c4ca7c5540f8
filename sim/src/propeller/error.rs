//! Errors of the propeller open-water models.
//!
//! Every constructor that reads coefficient data (TOML text of the assets in
//! `assets/propellers/`) or takes model parameters returns a [`PropellerError`] instead of
//! panicking. Each variant names the field (as a dotted TOML path, e.g.
//! `propellers.B4_70_1.a_t`) or the parameter that is wrong.

use thiserror::Error;

/// Error raised when propeller data or parameters are unusable.
#[derive(Debug, Error)]
pub enum PropellerError {
    /// The text is not valid TOML.
    #[error("propeller data is not valid TOML: {0}")]
    Toml(#[from] toml::de::Error),

    /// A required key is absent.
    #[error("propeller data: missing field `{field}`")]
    MissingField {
        /// Dotted path of the missing key.
        field: String,
    },

    /// A key holds a value of the wrong TOML type.
    #[error("propeller data: field `{field}` should be {expected}")]
    WrongType {
        /// Dotted path of the key.
        field: String,
        /// What was expected (e.g. "a number", "an array of numbers", "a table").
        expected: &'static str,
    },

    /// Arrays that must have matching lengths do not.
    #[error("propeller data: field `{field}` has {found} entries, expected {expected}")]
    LengthMismatch {
        /// Dotted path of the offending array.
        field: String,
        /// Expected number of entries.
        expected: usize,
        /// Number of entries found.
        found: usize,
    },

    /// A number is NaN or infinite.
    #[error("propeller data: field `{field}` is not a finite number")]
    NonFinite {
        /// Dotted path (with index for arrays) of the value.
        field: String,
    },

    /// A value lies outside its validity range.
    #[error("propeller: `{field}` = {value} is outside the valid range [{min}, {max}]")]
    OutOfRange {
        /// Name of the quantity (e.g. "P/D").
        field: String,
        /// Offending value.
        value: f64,
        /// Lower bound (inclusive).
        min: f64,
        /// Upper bound (inclusive).
        max: f64,
    },

    /// A parameter or a data entry is inconsistent for another reason.
    #[error("propeller: invalid `{field}`: {reason}")]
    Invalid {
        /// Name or dotted path of the quantity.
        field: String,
        /// What is wrong with it.
        reason: String,
    },

    /// A zero crossing that the construction needs was not found.
    #[error("propeller: no zero crossing of {what} found for J in [0, {j_max}]")]
    NoRoot {
        /// The function whose root was sought (e.g. "K_T(J) of Ka 4-70/19A at P/D 1").
        what: String,
        /// Upper end of the scanned J range.
        j_max: f64,
    },
}

/// Result alias of the propeller modules.
pub type Result<T> = std::result::Result<T, PropellerError>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_field() {
        let e = PropellerError::MissingField { field: "propellers.B4_70_1.a_t".into() };
        assert!(e.to_string().contains("propellers.B4_70_1.a_t"));
        let e = PropellerError::OutOfRange { field: "P/D".into(), value: 1.6, min: 0.6, max: 1.4 };
        let s = e.to_string();
        assert!(s.contains("P/D") && s.contains("1.6") && s.contains("1.4"), "{s}");
        let e = PropellerError::LengthMismatch { field: "kq.coef".into(), expected: 10, found: 9 };
        assert!(e.to_string().contains("kq.coef"));
    }

    #[test]
    fn toml_errors_convert() {
        let r: std::result::Result<toml::Table, _> = "a = [1,".parse::<toml::Table>();
        let e: PropellerError = r.unwrap_err().into();
        assert!(matches!(e, PropellerError::Toml(_)));
    }
}
