//! The store behind [`crate::Meshes`] and [`crate::Textures`]: values shared by handle and counted by the entities
//! that use them, so that what nothing uses any more is freed and a run of any length keeps memory flat.
//!
//! The lifetime rule: a value lives from `add` until the last entity that used it lets go of it (despawned, or its
//! handle component removed or replaced), and is freed at the next [`SharedStore::release_unused`] (each frame's
//! `First` schedule, by `release_unused_assets`). Deferring the release to the next frame keeps a handle that is
//! removed and inserted again in one frame alive. A value no entity has used yet stays until one does, or until it is
//! removed explicitly: a program may add a mesh now and spawn its users later. Freed slots are reused; a handle
//! carries its slot's generation, so a stale handle finds nothing instead of another value.

/// A slot index and the generation it was handed out in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) struct RawHandle {
    pub(crate) index: u32,
    pub(crate) generation: u32,
}

#[derive(Debug)]
struct Slot<T> {
    generation: u32,
    value: Option<T>,
    users: u32,
}

/// Values by generational handle, each with the count of entities using it.
#[derive(Debug)]
pub(crate) struct SharedStore<T> {
    slots: Vec<Slot<T>>,
    free: Vec<u32>,
    /// Handles whose count fell to zero since the last release (checked again then).
    unused: Vec<RawHandle>,
    live: usize,
    released: u64,
}

impl<T> Default for SharedStore<T> {
    fn default() -> Self {
        Self {
            slots: Vec::new(),
            free: Vec::new(),
            unused: Vec::new(),
            live: 0,
            released: 0,
        }
    }
}

impl<T> SharedStore<T> {
    /// Stores `value` in a free slot (or a new one) and returns its handle.
    pub(crate) fn add(&mut self, value: T) -> RawHandle {
        self.live += 1;
        if let Some(index) = self.free.pop() {
            let slot = &mut self.slots[index as usize];
            slot.value = Some(value);
            return RawHandle {
                index,
                generation: slot.generation,
            };
        }
        let index = u32::try_from(self.slots.len()).expect("fewer than 2³² live values");
        self.slots.push(Slot {
            generation: 0,
            value: Some(value),
            users: 0,
        });
        RawHandle { index, generation: 0 }
    }

    fn slot(&self, handle: RawHandle) -> Option<&Slot<T>> {
        self.slots
            .get(handle.index as usize)
            .filter(|s| s.generation == handle.generation && s.value.is_some())
    }

    fn slot_mut(&mut self, handle: RawHandle) -> Option<&mut Slot<T>> {
        self.slots
            .get_mut(handle.index as usize)
            .filter(|s| s.generation == handle.generation && s.value.is_some())
    }

    /// The value behind `handle`, unless it was freed.
    pub(crate) fn get(&self, handle: RawHandle) -> Option<&T> {
        self.slot(handle).and_then(|s| s.value.as_ref())
    }

    /// Every live value with its handle.
    pub(crate) fn iter(&self) -> impl Iterator<Item = (RawHandle, &T)> {
        self.slots.iter().enumerate().filter_map(|(i, s)| {
            let handle = RawHandle {
                index: i as u32,
                generation: s.generation,
            };
            s.value.as_ref().map(|v| (handle, v))
        })
    }

    /// Number of live values.
    pub(crate) fn len(&self) -> usize {
        self.live
    }

    /// How many values were ever freed: a cache keyed by handle needs sweeping when this changes.
    pub(crate) fn released(&self) -> u64 {
        self.released
    }

    /// How many entities use the value behind `handle` (0 for a freed one).
    pub(crate) fn users(&self, handle: RawHandle) -> u32 {
        self.slot(handle).map_or(0, |s| s.users)
    }

    /// Counts one more user of `handle` (nothing for a freed one).
    pub(crate) fn acquire(&mut self, handle: RawHandle) {
        if let Some(slot) = self.slot_mut(handle) {
            slot.users += 1;
        }
    }

    /// Counts one user fewer; at zero the value is freed at the next [`Self::release_unused`].
    pub(crate) fn release(&mut self, handle: RawHandle) {
        if let Some(slot) = self.slot_mut(handle) {
            slot.users = slot.users.saturating_sub(1);
            if slot.users == 0 {
                self.unused.push(handle);
            }
        }
    }

    /// Frees `handle`'s value now, whoever uses it, and returns it.
    pub(crate) fn remove(&mut self, handle: RawHandle) -> Option<T> {
        let slot = self.slot_mut(handle)?;
        let value = slot.value.take();
        slot.generation = slot.generation.wrapping_add(1);
        slot.users = 0;
        self.free.push(handle.index);
        self.live -= 1;
        self.released += 1;
        value
    }

    /// Frees every value whose last user let go of it since the last call and that nothing took up again; returns
    /// how many. Costs nothing when no count fell to zero.
    pub(crate) fn release_unused(&mut self) -> usize {
        let mut freed = 0;
        for handle in std::mem::take(&mut self.unused) {
            // Still the same value (not removed and its slot reused meanwhile), and still unused.
            if self.slot(handle).is_some_and(|s| s.users == 0) {
                self.remove(handle);
                freed += 1;
            }
        }
        freed
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_value_lives_until_its_last_user_lets_go_and_the_release_runs() {
        let mut store = SharedStore::default();
        let a = store.add("a");
        store.acquire(a);
        store.acquire(a);
        store.release(a);
        assert_eq!(store.release_unused(), 0, "one user is left");
        store.release(a);
        assert_eq!(store.get(a), Some(&"a"), "freed at the release, not before");
        assert_eq!(store.release_unused(), 1);
        assert_eq!((store.get(a), store.len(), store.released()), (None, 0, 1));
    }

    #[test]
    fn a_handle_taken_up_again_before_the_release_stays_and_an_unused_one_is_never_freed() {
        let mut store = SharedStore::default();
        let (a, b) = (store.add(1), store.add(2));
        store.acquire(a);
        store.release(a);
        store.acquire(a);
        assert_eq!(store.release_unused(), 0);
        assert_eq!((store.get(a), store.get(b)), (Some(&1), Some(&2)));
    }

    #[test]
    fn freed_slots_are_reused_and_stale_handles_find_nothing() {
        let mut store = SharedStore::default();
        let a = store.add(1);
        store.remove(a);
        let b = store.add(2);
        assert_eq!(a.index, b.index, "the slot is reused");
        assert_eq!((store.get(a), store.get(b)), (None, Some(&2)));
        store.acquire(a);
        store.release(a);
        assert_eq!(store.users(b), 0, "a stale handle counts nothing");
        assert_eq!(store.release_unused(), 0);
        assert_eq!(store.get(b), Some(&2));
    }

    #[test]
    fn a_value_removed_and_its_slot_reused_before_the_release_keeps_the_new_value() {
        let mut store = SharedStore::default();
        let a = store.add(1);
        store.acquire(a);
        store.release(a);
        store.remove(a);
        let b = store.add(2);
        assert_eq!(store.release_unused(), 0);
        assert_eq!(store.get(b), Some(&2));
    }
}
