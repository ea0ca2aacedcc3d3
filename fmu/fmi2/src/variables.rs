//! A model's variable table: one row per FMI scalar variable. It drives
//! the get/set dispatch of the adapter AND the generated
//! `modelDescription.xml`, GUID and variable lists, so they cannot drift
//! apart. A model keeps its own table; `S` says where a row's value lives.

/// FMI 2.0 base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    /// `fmi2Real`.
    Real,
    /// `fmi2Integer`.
    Integer,
    /// `fmi2Boolean`.
    Boolean,
    /// `fmi2String`.
    String,
    /// Read and written with `fmi2GetInteger`/`fmi2SetInteger`.
    Enumeration,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
/// FMI causality.
pub enum Causality {
    /// Set by the host before the run.
    Parameter,
    /// Set by the host between steps.
    Input,
    /// Computed by the FMU.
    Output,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
/// FMI variability.
pub enum Variability {
    /// Fixed after initialization.
    Fixed,
    /// A parameter the host may also set between communication steps.
    Tunable,
    /// Changes only at communication points (Integer and Boolean outputs).
    Discrete,
    /// A continuous-time quantity.
    Continuous,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
/// FMI `initial` attribute.
pub enum Initial {
    /// The start value is the value.
    Exact,
    /// Computed from other values.
    Calculated,
}

/// Start value (only inputs and parameters have one).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    /// No start value.
    None,
    /// A Real start value.
    Real(f64),
    /// An Integer or Enumeration start value.
    Integer(i32),
    /// A Boolean start value.
    Boolean(bool),
    /// A String start value.
    String(&'static str),
}

/// One row of a table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Var<S: 'static> {
    /// The variable's name (structured naming convention).
    pub name: &'static str,
    /// Value reference, unique over all types.
    pub vr: u32,
    /// Base type.
    pub ty: VarType,
    /// The enumeration type of an Enumeration variable.
    pub declared_type: Option<&'static str>,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `None` for inputs (the standard forbids `initial` there).
    pub initial: Option<Initial>,
    /// Start value.
    pub start: Start,
    /// Unit name from the model's units, or "" when dimensionless.
    pub unit: &'static str,
    /// What the variable is, for the XML and the docs.
    pub description: &'static str,
    /// Declared `min` and `max` (Real, Integer, Enumeration); a set value
    /// outside is refused by `fmi2Set*`.
    pub range: (Option<f64>, Option<f64>),
    /// Where its value lives in the model.
    pub slot: S,
}

impl<S: Copy> Var<S> {
    /// A continuous Real input starting at 0.
    pub const fn input(
        name: &'static str,
        vr: u32,
        unit: &'static str,
        description: &'static str,
        slot: S,
    ) -> Self {
        Var {
            name,
            vr,
            ty: VarType::Real,
            declared_type: None,
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            start: Start::Real(0.0),
            unit,
            description,
            range: (None, None),
            slot,
        }
    }

    /// A continuous Real output.
    pub const fn output(
        name: &'static str,
        vr: u32,
        unit: &'static str,
        description: &'static str,
        slot: S,
    ) -> Self {
        Var {
            name,
            vr,
            ty: VarType::Real,
            declared_type: None,
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            start: Start::None,
            unit,
            description,
            range: (None, None),
            slot,
        }
    }

    /// An Integer or Boolean output: discrete (FMI 2.0 forbids continuous).
    pub const fn output_discrete(
        name: &'static str,
        vr: u32,
        ty: VarType,
        description: &'static str,
        slot: S,
    ) -> Self {
        Var {
            ty,
            variability: Variability::Discrete,
            ..Self::output(name, vr, "", description, slot)
        }
    }

    /// A fixed parameter with its start value.
    pub const fn param(
        name: &'static str,
        vr: u32,
        ty: VarType,
        start: Start,
        unit: &'static str,
        description: &'static str,
        slot: S,
    ) -> Self {
        Var {
            name,
            vr,
            ty,
            declared_type: None,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            start,
            unit,
            description,
            range: (None, None),
            slot,
        }
    }

    /// The same parameter, settable between communication steps too.
    pub const fn tunable(self) -> Self {
        Var {
            variability: Variability::Tunable,
            ..self
        }
    }

    /// The same row with declared bounds (`None`: unbounded that side).
    pub const fn range(self, min: Option<f64>, max: Option<f64>) -> Self {
        Var {
            range: (min, max),
            ..self
        }
    }

    /// Why `x` is outside the declared range, if it is.
    pub fn out_of_range(&self, x: f64) -> Option<String> {
        let (lo, hi) = self.range;
        let fmt = |b: Option<f64>| b.map_or(String::new(), |b| b.to_string());
        let outside = lo.is_some_and(|lo| x < lo) || hi.is_some_and(|hi| x > hi);
        outside.then(|| match (lo, hi) {
            (Some(_), Some(_)) => format!(
                "{} = {x}: expected in [{}, {}] (its declared min and max)",
                self.name,
                fmt(lo),
                fmt(hi)
            ),
            (Some(_), None) => format!(
                "{} = {x}: expected >= {} (its declared min)",
                self.name,
                fmt(lo)
            ),
            _ => format!(
                "{} = {x}: expected <= {} (its declared max)",
                self.name,
                fmt(hi)
            ),
        })
    }

    /// The same row as an Enumeration of type `declared_type`.
    pub const fn enumeration(self, declared_type: &'static str) -> Self {
        Var {
            ty: VarType::Enumeration,
            declared_type: Some(declared_type),
            ..self
        }
    }
}

/// An enumeration type of a model description: its items as (value,
/// name, description).
#[derive(Debug, Clone, PartialEq)]
pub struct Enumeration {
    /// The type's name (`declaredType` of its variables).
    pub name: &'static str,
    /// What it enumerates.
    pub description: &'static str,
    /// (value, name, description) of each item.
    pub items: Vec<(i32, &'static str, &'static str)>,
}
