//! FMI 2.0 Co-Simulation adapter (being written).
