//! Each stage's Rust error as a status and the Rust error's own message.

use springgrid::GridError;
use springgrid::connection::ConnectError;
use springgrid::geometry::{SidesError, SurfaceError};
use springgrid::initial::InitialGridError;
use springgrid::lscm::LscmError;
use springgrid::quality::QualityError;
use springgrid::relaxation::RelaxError;

use crate::boundary::{Error, SG_FAILED, SG_INVALID_ARGUMENT, SG_INVALID_GEOMETRY};

// Unknown (future) variants fall to the status of the stage's most common kind of error.

impl From<SurfaceError> for Error {
    fn from(e: SurfaceError) -> Self {
        Error::geometry(format!("invalid surface: {e}"))
    }
}

impl From<SidesError> for Error {
    fn from(e: SidesError) -> Self {
        let status = match e {
            SidesError::CornerNotOnBoundary { .. }
            | SidesError::RepeatedCorner { .. }
            | SidesError::BadGrouping { .. } => SG_INVALID_ARGUMENT,
            _ => SG_INVALID_GEOMETRY,
        };
        Error::new(status, format!("invalid boundary sides: {e}"))
    }
}

impl From<LscmError> for Error {
    fn from(e: LscmError) -> Self {
        let status = match e {
            LscmError::PinOutOfRange { .. }
            | LscmError::PinsEqual { .. }
            | LscmError::PinsCoincident { .. } => SG_INVALID_ARGUMENT,
            LscmError::SolverFailed { .. } => SG_FAILED,
            _ => SG_INVALID_GEOMETRY,
        };
        Error::new(status, format!("parameterization failed: {e}"))
    }
}

impl From<InitialGridError> for Error {
    fn from(e: InitialGridError) -> Self {
        if e == InitialGridError::Cancelled {
            return Error::cancelled();
        }
        let status = match e {
            InitialGridError::DegenerateLine { .. } => SG_INVALID_GEOMETRY,
            _ => SG_INVALID_ARGUMENT,
        };
        Error::new(status, format!("initial grid failed: {e}"))
    }
}

impl From<RelaxError> for Error {
    fn from(e: RelaxError) -> Self {
        let status = match e {
            RelaxError::Diverged { .. } => SG_FAILED,
            _ => SG_INVALID_ARGUMENT,
        };
        Error::new(status, format!("relaxation failed: {e}"))
    }
}

impl From<ConnectError> for Error {
    fn from(e: ConnectError) -> Self {
        Error::invalid(format!("node connection failed: {e}"))
    }
}

impl From<QualityError> for Error {
    fn from(e: QualityError) -> Self {
        Error::invalid(format!("quality: {e}"))
    }
}

impl From<GridError> for Error {
    fn from(e: GridError) -> Self {
        match e {
            GridError::Surface(e) => e.into(),
            GridError::Sides(e) => e.into(),
            GridError::Lscm(e) => e.into(),
            GridError::InitialGrid(e) => e.into(),
            GridError::Relax(e) => e.into(),
            GridError::Connect(e) => e.into(),
            GridError::InvalidOptions(s) => Error::invalid(format!("invalid options: {s}")),
            GridError::InvalidInput(s) => {
                Error::new(SG_INVALID_GEOMETRY, format!("invalid input: {s}"))
            }
            GridError::Cancelled => Error::cancelled(),
            e @ GridError::NonFinite { .. } => Error::new(SG_FAILED, e.to_string()),
            e @ GridError::TooLarge { .. } => Error::invalid(e.to_string()),
        }
    }
}
