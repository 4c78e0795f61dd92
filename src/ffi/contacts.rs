//! Molecular contact areas, SAS areas and volumes through the C ABI: `evd_contacts_build`,
//! its accessors and `evd_contacts_free`. A thin layer over [`crate::contacts::contacts`] and
//! [`crate::contacts::atom_measures`].
//!
//! Failures: `EVD_ERR_NULL_POINTER` (any pointer argument NULL), `EVD_ERR_INVALID_ARGUMENT`
//! (`probe` negative or not finite, `max_edge_length` not positive and finite),
//! `EVD_ERR_TOO_LARGE` (the result cannot be allocated), `EVD_ERR_INTERNAL`. Outputs are
//! written only on success.

use super::build::{evd_diagram, try_map};
use super::edge_geometry::{invalid, require};
use super::guard::{guard, guard_value};
use super::status::evd_status;
use crate::contacts::{atom_measures, contacts, options_problem, ContactOptions};

/// Points per sphere of the Shrake–Rupley SAS areas computed by `evd_contacts_build` (the
/// default of the Rust API and of `evd contacts`).
pub const EVD_CONTACTS_SAS_POINTS: usize = 2000;

/// The contact of balls `a < b` across face `face` of the diagram: `area` is the part of the
/// face within distance `probe` of both balls (always > 0). Owned by an `evd_contacts`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct evd_contact {
    /// The face index in the diagram (as in `evd_diagram_faces`).
    pub face: u32,
    /// The smaller ball index.
    pub a: u32,
    /// The larger ball index.
    pub b: u32,
    /// The contact area.
    pub area: f64,
}

/// Per-ball results; all zero for a hidden ball. Owned by an `evd_contacts`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct evd_atom_measure {
    /// The solvent accessible surface area: the part of the SAS sphere (radius r + probe)
    /// outside every other SAS ball (Shrake–Rupley, `EVD_CONTACTS_SAS_POINTS` points).
    pub sas_area: f64,
    /// The volume of the ball's Voronoi region inside its SAS ball.
    pub volume: f64,
    /// The sum of the ball's contact areas.
    pub contact_area: f64,
}

/// The contacts of one diagram, opaque to C. Created by `evd_contacts_build`, owned by the
/// caller, released with `evd_contacts_free`. The arrays read from it are valid until then. It
/// is never modified after it is built, so several threads may read it at the same time.
pub struct evd_contacts {
    pairs: Vec<evd_contact>,
    atoms: Vec<evd_atom_measure>,
    anomalies: usize,
}

/// Computes the contact areas of every pair of balls of `d` sharing a face, with probe radius
/// `probe` (balls grow to r + probe; 1.4 for water), and for every ball its SAS area, the
/// volume of its region inside its SAS ball and its total contact area. `max_edge_length` is
/// the longest edge piece integrated with one 5-point Gauss rule (0.5 is the default of the
/// Rust API; areas hardly depend on it). No face is meshed.
///
/// Ownership: `d` is borrowed for the call (the result keeps no pointer to it). On success
/// `*out` receives a new `evd_contacts` owned by the caller, to be released with
/// `evd_contacts_free`.
///
/// # Safety
/// `d` must be NULL or a live diagram from `evd_build`; `out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_contacts_build(
    d: *const evd_diagram,
    probe: f64,
    max_edge_length: f64,
    out: *mut *mut evd_contacts,
) -> evd_status {
    const F: &str = "evd_contacts_build";
    guard(|| {
        require(F, &[(d.is_null(), "d"), (out.is_null(), "out")])?;
        let o = ContactOptions {
            probe,
            max_edge_length,
            sas_points: EVD_CONTACTS_SAS_POINTS,
        };
        if let Some(problem) = options_problem(&o) {
            return Err(invalid(F, problem));
        }
        // SAFETY: non-NULL and, by the contract, a live diagram.
        let core = unsafe { &(*d).core };
        let set = contacts(core, &o);
        let atoms = atom_measures(core, &set, &o);
        let boxed = Box::new(evd_contacts {
            pairs: try_map(&set.contacts, "contacts", |c| evd_contact {
                face: c.face,
                a: c.balls[0],
                b: c.balls[1],
                area: c.area,
            })?,
            atoms: try_map(&atoms, "atom measures", |m| evd_atom_measure {
                sas_area: m.sas_area,
                volume: m.volume,
                contact_area: m.contact_area,
            })?,
            anomalies: set.anomalies,
        });
        // SAFETY: non-NULL and, by the contract, writable.
        unsafe { out.write(Box::into_raw(boxed)) };
        Ok(())
    })
}

/// Releases contacts from `evd_contacts_build`, with the arrays read from them.
/// `contacts == NULL` is a no-op. Freeing the same contacts twice is undefined behaviour.
///
/// # Safety
/// `contacts` must be NULL or from `evd_contacts_build` and not freed yet.
#[no_mangle]
pub unsafe extern "C" fn evd_contacts_free(contacts: *mut evd_contacts) {
    guard_value((), || {
        if !contacts.is_null() {
            // SAFETY: by the contract, from Box::into_raw in evd_contacts_build, freed once.
            drop(unsafe { Box::from_raw(contacts) });
        }
    })
}

/// Shared body of the array accessors.
///
/// # Safety
/// Each pointer must be NULL or valid (`c` live contacts, `data` and `count` writable).
unsafe fn borrow<T>(
    function: &str,
    c: *const evd_contacts,
    data: *mut *const T,
    count: *mut usize,
    pick: impl FnOnce(&evd_contacts) -> &[T],
) -> evd_status {
    guard(|| {
        let pointers = [
            (c.is_null(), "contacts"),
            (data.is_null(), "data"),
            (count.is_null(), "count"),
        ];
        require(function, &pointers)?;
        // SAFETY: non-NULL and, by the contract, live contacts that nobody mutates.
        let items = pick(unsafe { &*c });
        let ptr = if items.is_empty() {
            std::ptr::null()
        } else {
            items.as_ptr()
        };
        // SAFETY: non-NULL and, by the contract, writable.
        unsafe {
            data.write(ptr);
            count.write(items.len());
        }
        Ok(())
    })
}

/// The contact pairs: on success `*pairs` points to `*count` contacts, one per face with a
/// positive contact area, in face order (NULL and 0 when there is none).
///
/// Ownership: the array is owned by `contacts`, valid until `evd_contacts_free(contacts)`; do
/// not write or free it.
///
/// # Safety
/// `contacts` must be NULL or live contacts from `evd_contacts_build`; `pairs` and `count`
/// NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_contacts_pairs(
    contacts: *const evd_contacts,
    pairs: *mut *const evd_contact,
    count: *mut usize,
) -> evd_status {
    unsafe { borrow("evd_contacts_pairs", contacts, pairs, count, |c| &c.pairs) }
}

/// The per-ball measures: on success `*atoms` points to `*count` entries, one per input ball in
/// input order (`*count` is the number of balls of the diagram; NULL and 0 for none).
///
/// Ownership: the array is owned by `contacts`, valid until `evd_contacts_free(contacts)`; do
/// not write or free it.
///
/// # Safety
/// `contacts` must be NULL or live contacts from `evd_contacts_build`; `atoms` and `count`
/// NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn evd_contacts_atoms(
    contacts: *const evd_contacts,
    atoms: *mut *const evd_atom_measure,
    count: *mut usize,
) -> evd_status {
    unsafe { borrow("evd_contacts_atoms", contacts, atoms, count, |c| &c.atoms) }
}

/// Writes into `*count` how many faces looked inconsistent while computing the contacts (their
/// boundary crossed the SAS circle an odd number of times, or their area came out clearly
/// negative): 0 normally; more means some areas may be wrong.
///
/// # Safety
/// `contacts` must be NULL or live contacts from `evd_contacts_build`; `count` NULL or
/// writable.
#[no_mangle]
pub unsafe extern "C" fn evd_contacts_anomalies(
    contacts: *const evd_contacts,
    count: *mut usize,
) -> evd_status {
    const F: &str = "evd_contacts_anomalies";
    guard(|| {
        require(
            F,
            &[(contacts.is_null(), "contacts"), (count.is_null(), "count")],
        )?;
        // SAFETY: both non-NULL and, by the contract, valid.
        unsafe { count.write((*contacts).anomalies) };
        Ok(())
    })
}
