//! The 1974 report's printed tables and their recomputation: Table 3-1 (star availability),
//! App. B.2 (covariance histories) and Table 3-5 (performance results).
//!
//! - [`table_3_1`]: Table 3-1 rows, recomputed with the 1974 list and with Hipparcos.
//! - [`b2`]: the App. B.2 PADSCO printouts beside the 1974-mode and corrected recomputations.
//! - [`table_3_5`]: Table 3-5 beside the 1974-mode and corrected recomputations.

pub mod b2;
pub mod table_3_1;
pub mod table_3_5;
