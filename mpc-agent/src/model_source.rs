//! The model an `Init` sends: MJCF text, or MJB bytes of this server's MuJoCo release.

use mpc_core::Model;

use crate::error::AgentError;

/// An `Init`'s model.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelSource {
    /// MJCF text (it should include no other file).
    Xml(String),
    /// MJB bytes, as `mj_saveModel` writes them, from the same MuJoCo release.
    Mjb(Vec<u8>),
}

impl ModelSource {
    /// What a request's `MjModel` holds: `None` when it holds nothing, an error when
    /// it holds both.
    pub fn of(mjb: Option<Vec<u8>>, xml: Option<String>) -> Result<Option<ModelSource>, AgentError> {
        match (mjb, xml) {
            (Some(_), Some(_)) => {
                Err(AgentError::InvalidArgument("the model is sent as mjb or as xml, not both".into()))
            }
            (Some(mjb), None) => Ok(Some(ModelSource::Mjb(mjb))),
            (None, Some(xml)) => Ok(Some(ModelSource::Xml(xml))),
            (None, None) => Ok(None),
        }
    }

    /// Compiles it; a model that does not load is `INVALID_ARGUMENT` with MuJoCo's message.
    pub fn load(self) -> Result<Model, AgentError> {
        match self {
            ModelSource::Xml(xml) => Model::from_xml_str("model.xml", &xml),
            ModelSource::Mjb(mjb) => Model::from_mjb("model.mjb", &mjb),
        }
        .map_err(|e| AgentError::InvalidArgument(e.to_string()))
    }
}
