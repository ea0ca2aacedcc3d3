//! Logging through the host's logger only: instance name, one of the
//! declared categories, and `fmi2SetDebugLogging` respected.

use super::types::{fmi2CallbackFunctions, fmi2Status};
use std::ffi::CString;

/// Declared log categories (also written to `LogCategories`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// Errors: the function, the variable, the expected and the actual value.
    StatusError,
    /// Warnings, e.g. an input without effect in this scene.
    StatusWarning,
    /// Mode changes.
    Events,
    /// Per step: force evaluations and steps.
    Solver,
    /// Every category.
    All,
}

/// (category, name, description), in `LogCategories` order.
pub const CATEGORIES: &[(Category, &str, &str)] = &[
    (
        Category::StatusError,
        "logStatusError",
        "errors: the function, the variable, the expected and the actual value",
    ),
    (
        Category::StatusWarning,
        "logStatusWarning",
        "warnings (e.g. an input without effect in this scene)",
    ),
    (
        Category::Events,
        "logEvents",
        "mode changes: initialization, scene built, reset, FMU state restored",
    ),
    (
        Category::Solver,
        "logSolver",
        "per step: integrator, force evaluations, steps taken",
    ),
    (Category::All, "logAll", "every message"),
];

impl Category {
    /// The name declared in `LogCategories`.
    pub fn name(self) -> &'static str {
        CATEGORIES[self as usize].1
    }
    /// The category of a declared name.
    pub fn from_name(name: &str) -> Option<Category> {
        CATEGORIES.iter().find(|c| c.1 == name).map(|c| c.0)
    }
}

/// The host's callbacks and which categories are on.
pub struct Logger {
    callbacks: fmi2CallbackFunctions,
    instance_name: CString,
    enabled: [bool; 5],
}

impl Logger {
    /// Errors and warnings are on unless switched off (their messages with a
    /// non-OK status reach the host anyway); the debug categories follow
    /// `logging_on`.
    pub fn new(callbacks: fmi2CallbackFunctions, instance_name: CString, logging_on: bool) -> Self {
        let mut l = Self {
            callbacks,
            instance_name,
            enabled: [true; 5],
        };
        l.set_all(logging_on);
        l.enabled[Category::StatusError as usize] = true;
        l.enabled[Category::StatusWarning as usize] = true;
        l
    }

    /// A logger that sends nothing (a call whose messages were already
    /// given, e.g. warnings replayed by a restored state).
    pub fn silent() -> Self {
        Self {
            callbacks: fmi2CallbackFunctions {
                logger: None,
                allocate_memory: None,
                free_memory: None,
                step_finished: None,
                component_environment: std::ptr::null_mut(),
            },
            instance_name: CString::default(),
            enabled: [false; 5],
        }
    }

    /// Every category on or off.
    pub fn set_all(&mut self, on: bool) {
        self.enabled = [on; 5];
    }

    /// One category on or off (`All`: every one).
    pub fn set(&mut self, c: Category, on: bool) {
        if c == Category::All {
            self.set_all(on);
        } else {
            self.enabled[c as usize] = on;
        }
    }

    /// Whether messages of category `c` reach the host.
    pub fn is_on(&self, c: Category) -> bool {
        self.enabled[c as usize] || self.enabled[Category::All as usize]
    }

    /// The host's name for this instance.
    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("?")
    }

    /// Send `message` (as is: `%` is escaped here) when `category` is on,
    /// and always with a status other than OK: a Warning, Discard, Error or
    /// Fatal is the host's only account of what went wrong, which
    /// `fmi2SetDebugLogging` (debug logging) may not take away.
    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        if status == fmi2Status::OK && !self.is_on(category) {
            return;
        }
        send(
            &self.callbacks,
            &self.instance_name,
            status,
            category,
            message,
        );
    }
}

/// Call the host logger, whatever the categories say (used before an
/// instance exists, e.g. when `fmi2Instantiate` refuses).
pub fn send(
    cb: &fmi2CallbackFunctions,
    instance_name: &CString,
    status: fmi2Status,
    category: Category,
    message: &str,
) {
    let Some(logger) = cb.logger else { return };
    let msg = CString::new(message.replace('%', "%%").replace('\0', " ")).unwrap_or_default();
    let cat = CString::new(category.name()).unwrap_or_default();
    // SAFETY: the host promised a valid logger; all strings outlive the call
    // and the message holds no format directive, so no variadic argument is read.
    unsafe {
        logger(
            cb.component_environment,
            instance_name.as_ptr(),
            status,
            cat.as_ptr(),
            msg.as_ptr(),
        )
    };
}
