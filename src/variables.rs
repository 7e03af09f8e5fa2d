//! The FMU variable table (being written).
