//! The node library: the project's embedded stdlib and definitions loaded from files.

pub mod nodedef;
