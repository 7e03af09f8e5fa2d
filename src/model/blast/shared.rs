//! A process-wide store of interpolation pieces, shared by every simulation in the
//! process: the simulations of a sweep share their charge, and a piece is expensive to
//! build. A piece depends only on its id, so where it comes from changes no result.

use std::collections::HashMap;
use std::hash::Hash;
use std::sync::Mutex;

/// At most this many pieces are kept per store (a few MB); then it starts again.
const MAX: usize = 4096;

/// The store: `static STORE: Store<Id, Piece> = Store::new();`.
pub struct Store<K, V>(Mutex<Option<HashMap<K, V>>>);

impl<K: Eq + Hash, V: Copy> Store<K, V> {
    pub const fn new() -> Self {
        Store(Mutex::new(None))
    }

    /// The piece `id`, built by `build` (outside the lock) and stored if missing.
    pub fn get_or_build(&self, id: K, build: impl FnOnce() -> V) -> V {
        // A panic elsewhere while holding the lock leaves the map as it was: still usable.
        let lock = || self.0.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(p) = lock().as_ref().and_then(|m| m.get(&id).copied()) {
            return p;
        }
        let piece = build();
        let mut guard = lock();
        let map = guard.get_or_insert_with(Default::default);
        if map.len() >= MAX {
            map.clear();
        }
        map.insert(id, piece);
        piece
    }
}
