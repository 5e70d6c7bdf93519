//! Loading a scenario: parse, apply `--set` overrides, validate, check the size budget.

use super::{Liquid, Material, Scenario, ScenarioError, budget, builtin, error, validate, wetting};

impl Scenario {
    /// Parse and validate TOML text; `origin` names the file in error messages.
    pub fn from_toml(text: &str, origin: &str) -> Result<Self, ScenarioError> {
        Self::parse_checked(text, origin, true)
    }

    /// Parse and validate; `budget`: also check the size budget ([`budget`]), which the
    /// file before its `--set` overrides is spared (an override may be what fits it).
    fn parse_checked(text: &str, origin: &str, budget: bool) -> Result<Self, ScenarioError> {
        if let Some(key) = wetting::missing_model(text) {
            let models = &wetting::WettingModel::NAMES[1..];
            let msg = format!(
                "has no effect: [wetting] has no `model`, and the default is \"none\" (no \
                 surface tension); set model = one of {}, or \"none\" to switch the table off",
                models.join(", ")
            );
            return Err(error::at_key(text, origin, &key, msg));
        }
        let sc: Scenario = toml::from_str(text).map_err(|e| error::from_toml(e, text, origin))?;
        let mut sc = sc;
        let at = |(key, msg): (String, String)| error::at_key(text, origin, &key, msg);
        validate::validate(&sc).map_err(at)?;
        if budget {
            budget::check_particles(&sc).map_err(at)?;
            budget::check_run_length(&sc).map_err(at)?;
        }
        sc.source = Some((origin.to_string(), text.to_string()));
        Ok(sc)
    }

    /// Parse, apply `key=value` overrides (TOML values, dotted keys), then validate.
    pub fn from_toml_with_overrides(
        text: &str,
        origin: &str,
        overrides: &[String],
    ) -> Result<Self, ScenarioError> {
        if overrides.is_empty() {
            return Self::from_toml(text, origin);
        }
        Self::parse_checked(text, origin, false)?;
        let mut table: toml::Table =
            toml::from_str(text).map_err(|e| error::from_toml(e, text, origin))?;
        for o in overrides {
            error::apply_override(&mut table, o)?;
        }
        let merged = toml::to_string(&table).map_err(|e| ScenarioError::Override {
            setting: overrides.join(" "),
            message: e.to_string(),
        })?;
        let set_origin = format!("{origin} after --set {}", overrides.join(" --set "));
        Self::from_toml(&merged, &set_origin)
    }

    /// The liquid's density and viscosity (validated to exist).
    pub fn liquid(&self) -> Liquid {
        let m = self.material(&self.fluid.material).unwrap_or_default();
        Liquid {
            density: m.density.unwrap_or(f64::NAN),
            viscosity: m.viscosity.unwrap_or(f64::NAN),
            surface_tension: m.surface_tension.unwrap_or(f64::NAN),
        }
    }

    /// A material from the scenario's table, else from the built-in library.
    pub fn material(&self, name: &str) -> Option<Material> {
        self.materials
            .get(name)
            .cloned()
            .or_else(|| builtin::material(name))
    }

    /// Number of steps to run (from `steps` or `end_time / dt`).
    pub fn total_steps(&self) -> u64 {
        match (self.numerics.steps, self.numerics.end_time) {
            (Some(s), _) => s,
            (None, Some(t)) => (t / self.numerics.dt - 1e-9).ceil().max(0.0) as u64,
            (None, None) => 0,
        }
    }

    /// An error found after parsing (e.g. while building the geometry), at its key's line.
    pub fn error_at(&self, key: &str, message: String) -> ScenarioError {
        let (origin, text) = self
            .source
            .clone()
            .unwrap_or_else(|| (self.name.clone(), String::new()));
        error::at_key(&text, &origin, key, message)
    }

    /// The scenario as normalised TOML (what was actually run).
    pub fn to_toml(&self) -> String {
        toml::to_string_pretty(self).unwrap_or_default()
    }
}
