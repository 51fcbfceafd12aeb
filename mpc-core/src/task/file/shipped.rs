//! The task files this crate ships, carried inside it with their models, so that
//! `--task go1-walk` runs anywhere with no file: each is read exactly as a user's file
//! would be (the text in `mpc-core/tasks/`, the model in `mpc-core/models/`).

use crate::engine::Model;
use crate::error::Result;
use crate::task::file::load::TaskFile;

/// A shipped task file: its name, its TOML, and its model's file name and MJCF.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shipped {
    /// The name `--task` takes.
    pub name: &'static str,
    /// The file's text.
    pub toml: &'static str,
    /// The model's file name, in `mpc-core/models/` (and `assets/`).
    pub asset: &'static str,
    /// The model's MJCF.
    pub mjcf: &'static str,
}

/// Every shipped task file, in the order `mpc tasks` lists them.
pub const SHIPPED: [Shipped; 4] = [
    Shipped {
        name: "walker-file",
        toml: include_str!("../../../tasks/walker.toml"),
        asset: "walker.xml",
        mjcf: include_str!("../../../models/walker.xml"),
    },
    Shipped {
        name: "go1-stand",
        toml: include_str!("../../../tasks/go1-stand.toml"),
        asset: "go1.xml",
        mjcf: include_str!("../../../models/go1.xml"),
    },
    Shipped {
        name: "go1-walk",
        toml: include_str!("../../../tasks/go1-walk.toml"),
        asset: "go1.xml",
        mjcf: include_str!("../../../models/go1.xml"),
    },
    Shipped {
        name: "h1-balance",
        toml: include_str!("../../../tasks/h1-balance.toml"),
        asset: "h1.xml",
        mjcf: include_str!("../../../models/h1.xml"),
    },
];

impl Shipped {
    /// The shipped task file named `name`, if there is one.
    pub fn find(name: &str) -> Option<Shipped> {
        SHIPPED.into_iter().find(|s| s.name == name)
    }

    /// Its file, parsed (named `mpc-core/tasks/NAME.toml` in errors).
    pub fn file(self) -> Result<TaskFile> {
        TaskFile::parse(format!("mpc-core/tasks/{}.toml", self.file_stem()), self.toml.to_string())
    }

    /// Its built-in model, compiled from the MJCF carried inside the crate.
    pub fn model(self) -> Result<Model> {
        Model::from_xml_str(self.asset, self.mjcf)
    }

    /// The file's stem in `mpc-core/tasks/`.
    fn file_stem(self) -> &'static str {
        self.name.strip_suffix("-file").unwrap_or(self.name)
    }
}
