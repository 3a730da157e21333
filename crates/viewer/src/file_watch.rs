//! Watching the opened file with notify (inotify on Linux): a change to it sets a flag and wakes the viewer's
//! event loop, which otherwise sleeps. The folder is watched, not the file, so that an editor's save by rename is
//! seen too.

use std::ffi::OsString;
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use bevy_ecs::resource::Resource;
use notify::Watcher;

/// How a watcher wakes the viewer: the runner's event-loop proxy.
#[derive(Resource, Clone)]
pub struct WakeViewer(pub Arc<dyn Fn() + Send + Sync>);

impl std::fmt::Debug for WakeViewer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("WakeViewer")
    }
}

/// A watch on one file.
pub struct FileWatch {
    _watcher: notify::RecommendedWatcher,
    changed: Arc<AtomicBool>,
}

impl std::fmt::Debug for FileWatch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FileWatch")
            .field("changed", &self.changed.load(Ordering::Relaxed))
            .finish()
    }
}

impl FileWatch {
    /// Watches `path` (through its folder), calling `wake` on each change.
    pub fn new(path: &Path, wake: Option<WakeViewer>) -> Result<Self, notify::Error> {
        let changed = Arc::new(AtomicBool::new(false));
        let name: Option<OsString> = path.file_name().map(|n| n.to_os_string());
        let folder = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => Path::new(".").to_path_buf(),
        };
        let flag = changed.clone();
        let mut watcher = notify::recommended_watcher(move |event: notify::Result<notify::Event>| {
            let Ok(event) = event else { return };
            let ours = event
                .paths
                .iter()
                .any(|p| p.file_name().map(|n| n.to_os_string()) == name);
            if ours && (event.kind.is_modify() || event.kind.is_create()) {
                flag.store(true, Ordering::SeqCst);
                if let Some(wake) = &wake {
                    (wake.0)();
                }
            }
        })?;
        watcher.watch(&folder, notify::RecursiveMode::NonRecursive)?;
        Ok(Self {
            _watcher: watcher,
            changed,
        })
    }

    /// Whether the file changed since the last call.
    pub fn take_changed(&self) -> bool {
        self.changed.swap(false, Ordering::SeqCst)
    }
}
