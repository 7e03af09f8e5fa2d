//! Units of the tables.

pub(super) const DEG: Option<&str> = Some("deg");
pub(super) const DEG_S: Option<&str> = Some("deg/s");
pub(super) const KPA: Option<&str> = Some("kPa");
pub(super) const MS: Option<&str> = Some("ms");
pub(super) const M: Option<&str> = Some("m");
pub(super) const M_S: Option<&str> = Some("m/s");
pub(super) const KG: Option<&str> = Some("kg");
pub(super) const RAD: Option<&str> = Some("rad");
pub(super) const RAD_S: Option<&str> = Some("rad/s");
pub(super) const S: Option<&str> = Some("s");
pub(super) const ONE: Option<&str> = Some("1");
