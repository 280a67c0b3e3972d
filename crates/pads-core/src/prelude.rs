//! The names most programs use: `use pads_core::prelude::*;`.

pub use crate::analysis::{self, Engine};
pub use crate::availability::{self, AvailabilityInput, AvailabilityResult};
pub use crate::budget::{self, BudgetResult};
pub use crate::catalog::{Catalog, CatalogName, PreparedCatalog};
pub use crate::covariance::{
    self, CovarianceConfig, CovarianceResult, FilterConfig, RunOptions, Schedule,
};
pub use crate::error::{PadsError, ScenarioError, ValidationErrors};
pub use crate::fidelity::Fidelity;
pub use crate::gyro::{GyroModel, GyroPreset};
pub use crate::orbit::Orbit;
pub use crate::scenario::{ResolvedScenario, Scenario};
pub use crate::tracker::TrackerConfig;
pub use crate::tracker::kinds::TrackerKind;
