//! The process's registry of reflection models: a fixed number of write-once slots, so that looking a model up
//! (per light and pixel in the reference renderers) takes no lock.

use std::any::TypeId;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{LazyLock, Mutex, OnceLock};

use thiserror::Error;

use super::{BlinnPhong, BlinnPhongMatched, Phong, ReflectionModel, SpecularModel, check_wgsl};

/// How many reflection models a process can register, the three built-ins included.
pub const MAX_REFLECTION_MODELS: usize = 64;

/// Why a reflection model was refused, or a name not found.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum ReflectionModelError {
    /// The model's name is not an identifier.
    #[error("reflection model name {0:?} is not an identifier ([A-Za-z_][A-Za-z0-9_]*)")]
    BadName(String),
    /// The WGSL function's name is not an identifier.
    #[error("reflection model {model}: WGSL function name {function:?} is not an identifier")]
    BadFunctionName {
        /// The model.
        model: String,
        /// The function name it gave.
        function: String,
    },
    /// Another model has the name.
    #[error("reflection model {0} is already registered as a different model")]
    NameTaken(String),
    /// Another model defines the WGSL function.
    #[error("reflection model {model}: WGSL function {function} is already defined by reflection model {by}")]
    FunctionTaken {
        /// The model refused.
        model: String,
        /// The function name.
        function: String,
        /// The model that has it.
        by: String,
    },
    /// The model's WGSL does not compile with the fixed interface, or its function lacks the fixed signature.
    #[error("reflection model {model}: its WGSL does not compile:\n{message}")]
    Wgsl {
        /// The model.
        model: String,
        /// naga's message.
        message: String,
    },
    /// Every slot is taken.
    #[error("reflection model {0}: no room, {MAX_REFLECTION_MODELS} models are registered already")]
    Full(String),
    /// No model is registered under the name.
    #[error("unknown reflection model {name:?}; registered: {registered}")]
    Unknown {
        /// The name asked for.
        name: String,
        /// The names registered, comma-separated.
        registered: String,
    },
}

struct Entry {
    model: Box<dyn ReflectionModel>,
    type_id: TypeId,
}

struct Registry {
    slots: [OnceLock<Entry>; MAX_REFLECTION_MODELS],
    count: AtomicUsize,
    writer: Mutex<()>,
}

fn entry<M: ReflectionModel>(model: M) -> Entry {
    Entry {
        model: Box::new(model),
        type_id: TypeId::of::<M>(),
    }
}

static REGISTRY: LazyLock<Registry> = LazyLock::new(|| {
    let registry = Registry {
        slots: std::array::from_fn(|_| OnceLock::new()),
        count: AtomicUsize::new(3),
        writer: Mutex::new(()),
    };
    // The built-ins' WGSL is checked by a test, not in every process.
    let builtins = [entry(Phong), entry(BlinnPhong), entry(BlinnPhongMatched)];
    for (slot, e) in registry.slots.iter().zip(builtins) {
        let _ = slot.set(e);
    }
    registry
});

fn is_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// The model with id `index`, if registered.
pub(super) fn model_at(index: usize) -> Option<&'static dyn ReflectionModel> {
    REGISTRY.slots.get(index)?.get().map(|e| e.model.as_ref())
}

/// How many models are registered (the built-ins included); ids are `0..registered_count()`. The GPU renderer
/// recomposes its shaders when this grows.
pub fn registered_count() -> usize {
    REGISTRY.count.load(Ordering::Acquire)
}

/// Every registered model with its id, in id order.
pub fn registered() -> impl Iterator<Item = (SpecularModel, &'static dyn ReflectionModel)> {
    (0..registered_count()).filter_map(|i| Some((SpecularModel::from_index(i), model_at(i)?)))
}

/// The id of the model named `name`.
pub(super) fn find(name: &str) -> Result<SpecularModel, ReflectionModelError> {
    registered()
        .find(|(_, m)| m.name() == name)
        .map(|(id, _)| id)
        .ok_or_else(|| ReflectionModelError::Unknown {
            name: name.to_string(),
            registered: registered().map(|(_, m)| m.name()).collect::<Vec<_>>().join(", "),
        })
}

/// Registers `model` and returns the id a material selects it by. Its name and function name must be identifiers
/// not used by another model, and its WGSL must compile with the fixed interface and every registered model
/// ([`check_wgsl`]): otherwise it is refused here, with naga's message, not at the first frame. Registering the
/// same type under the same name again returns the id it has.
pub fn register<M: ReflectionModel>(model: M) -> Result<SpecularModel, ReflectionModelError> {
    let name = model.name();
    if !is_identifier(name) {
        return Err(ReflectionModelError::BadName(name.to_string()));
    }
    if !is_identifier(model.wgsl_function()) {
        return Err(ReflectionModelError::BadFunctionName {
            model: name.to_string(),
            function: model.wgsl_function().to_string(),
        });
    }
    let registry = &*REGISTRY;
    let _writer = registry.writer.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    for (id, other) in registered() {
        if other.name() == name {
            let same = registry.slots[id.index()].get().map(|e| e.type_id) == Some(TypeId::of::<M>());
            return if same {
                Ok(id)
            } else {
                Err(ReflectionModelError::NameTaken(name.to_string()))
            };
        }
        if other.wgsl_function() == model.wgsl_function() {
            return Err(ReflectionModelError::FunctionTaken {
                model: name.to_string(),
                function: model.wgsl_function().to_string(),
                by: other.name().to_string(),
            });
        }
    }
    let count = registered_count();
    if count >= MAX_REFLECTION_MODELS {
        return Err(ReflectionModelError::Full(name.to_string()));
    }
    check_wgsl(&model).map_err(|message| ReflectionModelError::Wgsl {
        model: name.to_string(),
        message,
    })?;
    if registry.slots[count].set(entry(model)).is_err() {
        // Only this function writes slots, under the writer lock, and only the slot at `count`.
        return Err(ReflectionModelError::Full(name.to_string()));
    }
    registry.count.store(count + 1, Ordering::Release);
    Ok(SpecularModel::from_index(count))
}
