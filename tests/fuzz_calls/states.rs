//! The fuzzer's FMU-state calls: get, set, free, serialize and deserialize, with
//! garbage, truncated, altered and foreign states.

use super::*;

impl Fuzzer {
    // --- FMU states --------------------------------------------------------------------------

    pub(super) fn state_call(&mut self, i: usize) {
        let api = api();
        let c = self.c(i);
        let which = self.rng.below(6);
        let foreign: fmi2FMUstate = self.foreign.as_mut_ptr().cast();
        match which {
            0 => {
                let func = "fmi2GetFMUstate";
                // NULL pointer, NULL *FMUstate (new), one of ours (overwritten), a foreign one.
                let variant = self.rng.below(6);
                let reuse = if variant == 2 && !self.saved.is_empty() { Some(self.rng.below(self.saved.len())) } else { None };
                let mut slot: fmi2FMUstate = match (variant, reuse) {
                    (2, Some(k)) => self.saved[k].ptr,
                    (3, _) => foreign,
                    _ => ptr::null_mut(),
                };
                let before = slot;
                self.count(func);
                self.note(format!("{func} slot {i} variant {variant}"));
                // SAFETY: NULL or a writable fmi2FMUstate.
                let s = unsafe { (api.fmi2GetFMUstate)(c, if variant == 4 { ptr::null_mut() } else { &mut slot }) };
                if !self.legal(i, func) {
                    return self.expect_illegal(i, func, s);
                }
                let shadow = self.slots[i].as_ref().unwrap().shadow.clone();
                match (variant, reuse) {
                    (4, _) => self.check(i, func, s, ERROR, Some("FMUstate is NULL")),
                    (3, _) => {
                        self.check(i, func, s, ERROR, Some("neither NULL nor"));
                        assert_eq!(slot, before);
                    }
                    (2, Some(k)) => {
                        self.check(i, func, s, OK, None);
                        assert_eq!(slot, before, "an existing state is overwritten in place");
                        self.saved[k].shadow = shadow;
                    }
                    _ => {
                        self.check(i, func, s, OK, None);
                        assert!(!slot.is_null());
                        self.saved.push(Saved { ptr: slot, shadow });
                    }
                }
            }
            1 => {
                let func = "fmi2SetFMUstate";
                let variant = self.rng.below(6);
                let pick = if variant >= 2 && !self.saved.is_empty() { Some(self.rng.below(self.saved.len())) } else { None };
                let p = match (variant, pick) {
                    (0, _) => ptr::null_mut(),
                    (1, _) => foreign,
                    (_, Some(k)) => self.saved[k].ptr,
                    _ => ptr::null_mut(),
                };
                self.count(func);
                self.note(format!("{func} slot {i} variant {variant} pick {pick:?}"));
                // SAFETY: NULL, foreign (refused by its magic) or a live state.
                let s = unsafe { (api.fmi2SetFMUstate)(c, p) };
                if !self.legal(i, func) {
                    return self.expect_illegal(i, func, s);
                }
                match pick {
                    Some(k) if variant >= 2 => {
                        self.check(i, func, s, OK, None);
                        let restored = self.saved[k].shadow.clone();
                        *self.sh(i) = restored;
                    }
                    _ => self.check(i, func, s, ERROR, Some(if variant == 1 { "not an FMU state" } else { "FMUstate is NULL" })),
                }
            }
            2 => {
                let func = "fmi2FreeFMUstate";
                let variant = self.rng.below(5);
                let pick = if variant >= 2 && !self.saved.is_empty() { Some(self.rng.below(self.saved.len())) } else { None };
                let mut slot: fmi2FMUstate = match (variant, pick) {
                    (1, _) => foreign,
                    (_, Some(k)) => self.saved[k].ptr,
                    _ => ptr::null_mut(),
                };
                let null_ptr = variant == 0 && self.rng.chance(0.5);
                self.count(func);
                self.note(format!("{func} slot {i} variant {variant} pick {pick:?}"));
                // SAFETY: NULL or a writable fmi2FMUstate holding NULL, foreign or ours.
                let s = unsafe { (api.fmi2FreeFMUstate)(c, if null_ptr { ptr::null_mut() } else { &mut slot }) };
                if !self.legal(i, func) {
                    return self.expect_illegal(i, func, s);
                }
                match (variant, pick) {
                    (0, _) if null_ptr => self.check(i, func, s, ERROR, Some("FMUstate is NULL")),
                    (1, _) => self.check(i, func, s, ERROR, Some("not an FMU state")),
                    (_, Some(k)) => {
                        self.check(i, func, s, OK, None);
                        assert!(slot.is_null(), "fmi2FreeFMUstate sets *FMUstate to NULL");
                        self.saved.swap_remove(k);
                    }
                    _ => self.check(i, func, s, OK, None), // *FMUstate NULL: nothing to free
                }
            }
            3 | 4 => {
                // Size and serialize, in all their argument errors.
                let variant = self.rng.below(7);
                let pick = if !self.saved.is_empty() { Some(self.rng.below(self.saved.len())) } else { None };
                let p = match (variant, pick) {
                    (0, _) => ptr::null_mut(),
                    (1, _) => foreign,
                    (_, Some(k)) => self.saved[k].ptr,
                    _ => ptr::null_mut(),
                };
                let mut size = 0usize;
                let func = "fmi2SerializedFMUstateSize";
                self.count(func);
                self.note(format!("{func} slot {i} variant {variant} pick {pick:?}"));
                // SAFETY: NULL or writable.
                let s = unsafe { (api.fmi2SerializedFMUstateSize)(c, p, if variant == 2 { ptr::null_mut() } else { &mut size }) };
                if !self.legal(i, func) {
                    return self.expect_illegal(i, func, s);
                }
                let ours = pick.is_some() && variant >= 2;
                match variant {
                    0 => return self.check(i, func, s, ERROR, Some("FMUstate is NULL")),
                    1 => return self.check(i, func, s, ERROR, Some("not an FMU state")),
                    2 if ours => return self.check(i, func, s, ERROR, Some("size is NULL")),
                    _ if !ours => return self.check(i, func, s, ERROR, Some("FMUstate is NULL")),
                    _ => self.check(i, func, s, OK, None),
                }
                assert!(size > 16, "serialized size {size}");
                let func = "fmi2SerializeFMUstate";
                let mut buf = vec![0u8; size + 8];
                let (len, null_buf) = match variant {
                    3 => (size - 1 - self.rng.below(size - 1), false),
                    4 => (size, true),
                    5 => (size + 8, false),
                    _ => (size, false),
                };
                self.count(func);
                self.note(format!("{func} slot {i} len {len} of {size} null {null_buf}"));
                // SAFETY: NULL or `len` writable bytes.
                let s = unsafe {
                    (api.fmi2SerializeFMUstate)(c, p, if null_buf { ptr::null_mut() } else { buf.as_mut_ptr().cast() }, len)
                };
                if null_buf {
                    return self.check(i, func, s, ERROR, Some("serializedState is NULL"));
                }
                if len < size {
                    return self.check(i, func, s, ERROR, Some("too small"));
                }
                self.check(i, func, s, OK, None);
                buf.truncate(size);
                assert!(buf.starts_with(b"QBLASTFS"));
                let shadow = self.saved[pick.unwrap()].shadow.clone();
                if self.bytes.len() > 16 {
                    self.bytes.swap_remove(0);
                }
                self.bytes.push(Bytes { data: buf, shadow });
            }
            _ => self.deserialize(i),
        }
    }

    pub(super) fn deserialize(&mut self, i: usize) {
        let api = api();
        let func = "fmi2DeSerializeFMUstate";
        let c = self.c(i);
        let variant = self.rng.below(10);
        let pick = if !self.bytes.is_empty() { Some(self.rng.below(self.bytes.len())) } else { None };
        // The bytes to read, and whether they are good.
        let (data, good, needle): (Vec<u8>, bool, Option<&str>) = match (variant, pick) {
            (0, _) => ((0..self.rng.below(600)).map(|_| self.rng.next() as u8).collect(), false, None),
            (1, Some(k)) => {
                let b = &self.bytes[k].data;
                let cut = self.rng.below(b.len());
                (b[..cut].to_vec(), false, None)
            }
            (2, Some(k)) => {
                let mut b = self.bytes[k].data.clone();
                b[8] = b[8].wrapping_add(1 + self.rng.below(200) as u8); // the format version
                (b, false, Some("format version"))
            }
            (3, Some(k)) => {
                let mut b = self.bytes[k].data.clone();
                b.push(self.rng.next() as u8);
                (b, false, Some("unexpected bytes"))
            }
            (4, Some(k)) => {
                // The GUID: same length, one character changed.
                let mut b = self.bytes[k].data.clone();
                let at = 16 + self.rng.below(30);
                b[at] ^= 0x01;
                (b, false, Some("different FMU"))
            }
            (5, Some(k)) if self.bytes[k].shadow.has_sim => {
                // One byte of the simulation block (checksummed) altered.
                let mut b = self.bytes[k].data.clone();
                let n = b.len();
                let at = n - 1 - self.rng.below(200.min(n / 3));
                b[at] ^= 1 << self.rng.below(8);
                (b, false, Some("simulation"))
            }
            (6, _) => (Vec::new(), false, Some("too few")),
            (_, Some(k)) => (self.bytes[k].data.clone(), true, None),
            _ => (b"QBLASTFS".to_vec(), false, Some("truncated")),
        };
        let null_bytes = variant == 6 && self.rng.chance(0.5);
        let null_slot = variant == 9 && self.rng.chance(0.3);
        let mut slot: fmi2FMUstate = ptr::null_mut();
        self.count(func);
        self.note(format!("{func} slot {i} variant {variant} len {} good {good}", data.len()));
        // SAFETY: NULL or `len` readable bytes; NULL or a writable slot.
        let s = unsafe {
            (api.fmi2DeSerializeFMUstate)(
                c,
                if null_bytes { ptr::null() } else { data.as_ptr().cast() },
                if null_bytes { 16 } else { data.len() },
                if null_slot { ptr::null_mut() } else { &mut slot },
            )
        };
        if !self.legal(i, func) {
            return self.expect_illegal(i, func, s);
        }
        if null_bytes {
            return self.check(i, func, s, ERROR, Some("serializedState is NULL"));
        }
        if null_slot {
            return self.check(i, func, s, ERROR, Some("FMUstate is NULL"));
        }
        if !good {
            self.check(i, func, s, ERROR, needle.or(Some("cannot read the serialized FMU state")));
            assert!(slot.is_null());
            return;
        }
        if s != OK {
            // Bytes this FMU wrote and now refuses: say why (the instance may have no logger).
            let why = quadblast::fmu::instance::decode_state(&data, self.model).err();
            let sh = &self.bytes[pick.unwrap()].shadow;
            self.fail(&format!("{func}: its own serialized state refused: {why:?} (saved in {:?}, extreme parameters {})", sh.st, sh.extreme));
        }
        self.check(i, func, s, OK, None);
        assert!(!slot.is_null());
        let shadow = self.bytes[pick.unwrap()].shadow.clone();
        self.saved.push(Saved { ptr: slot, shadow });
    }
}
