//! The two vertices a double tangent sphere parts into, and the edges that join them to each
//! other and to the other vertices of a tie there.
//!
//! Where gates and a ball x have a double tangent sphere, the perturbation of the radii
//! (`perturbation.rs`) can part it into two spheres, at order √ε on either side along the
//! gates' trisector (`exact_parting.rs`); where other balls touch the sphere too, the tie's
//! other vertices are at order ε. A double sphere that no other ball touches is a tie of its
//! four balls alone, its two parted spheres joined by the edges that run inwards. Each parted
//! sphere is a vertex when every tied ball is clear of it: a ball off the circle of the four's
//! touching directions is clear on one side only, one on it by its own s².
//!
//! Along any trisector through the tie, then, the events come in the order of s: the parted
//! spheres of the balls on the gates' circle at ±s (each where its gap changes sign), the
//! tie's first-order vertices all at s = 0. An edge leaving a parted vertex runs towards
//! s = 0 or away, as the gap of the ball it leaves grows, and ends at the first event on its
//! way, or leaves the tie.

use super::ties::{quadruples, NearTies, TieExit};
use super::vertices::Unmade;
use super::{degenerate, omit, sorted4, Joined, Tracer};
use crate::diagram::Vertex;
use crate::edge_frame::EdgeFrame;
use crate::error::Error;
use crate::far::vertex_emptiness;
use crate::predicates::{self, CircleBall, TrisectorTie};
use crate::search::Hit;
use glam::DVec4;
use std::cmp::Ordering;

impl Tracer<'_, '_> {
    /// Whether vertex `v` is one of the two spheres a double sphere parts into.
    #[inline]
    pub(super) fn is_parted(&self, v: u32) -> bool {
        self.has_parted.get(v as usize / 64).is_some_and(|bits| bits >> (v % 64) & 1 != 0)
    }

    /// Whether the one tangent sphere of the balls of `quad` is a double root, decided exactly:
    /// no vertex as it stands, but two or none (`predicates::is_double_tangent_sphere`).
    pub(super) fn is_double_sphere(&self, quad: [u32; 4]) -> bool {
        let b = quad.map(|b| self.scene.ball(b));
        predicates::is_double_tangent_sphere([&b[0], &b[1], &b[2], &b[3]])
    }

    /// The tie along the trisector of `gates` at their double sphere with ball `x`.
    fn trisector_tie(&self, gates: [u32; 3], x: u32) -> Option<TrisectorTie> {
        let g = gates.map(|b| self.scene.ball(b));
        TrisectorTie::new([&g[0], &g[1], &g[2]], &self.scene.ball(x))
    }

    /// Ball z's gap coefficients along `tie`, when it is on the tie's circle.
    fn circle_ball(&self, tie: &TrisectorTie, z: u32) -> Option<CircleBall> {
        tie.circle_ball(&self.scene.ball(z))
    }

    /// The label of the parted sphere of `gates` and `x` on `side` of `tie` (along its +T for
    /// `Greater`).
    fn label_on_side(&self, tie: &TrisectorTie, side: Ordering, gates: [u32; 3], x: u32) -> Option<u32> {
        let quad = sorted4([gates[0], gates[1], gates[2], x]).map(|b| self.scene.ball(b));
        tie.label_on_side(side, [&quad[0], &quad[1], &quad[2], &quad[3]])
    }

    /// The tie of vertex `v`'s balls but `slot`, at the double sphere of all four (a parted
    /// vertex's), with the side of it that `v` is on.
    fn parted_side(&self, v: u32, slot: u8) -> Option<(TrisectorTie, Ordering)> {
        let rec = self.traced.vertices[v as usize];
        let tie = self.trisector_tie(omit(rec.balls, slot), rec.balls[slot as usize])?;
        let quad = rec.balls.map(|b| self.scene.ball(b));
        let side = tie.side_of_label(u32::from(self.traced.spheres[v as usize]), [&quad[0], &quad[1], &quad[2], &quad[3]])?;
        Some((tie, side))
    }

    /// The edge from a first-order vertex of a tie, of `gates` and leaving ball `leaving`, that
    /// no tied ball ends at order ε: it ends at the nearest of the parted spheres of the gates
    /// with the balls of `parted` (on their circle, clear at the tie), on the side it leaves to.
    pub(super) fn first_parting(&self, gates: [u32; 3], leaving: u32, parted: &[u32], balls: &[u32; 4]) -> Result<TieExit, Error> {
        let refused = || degenerate("a parted sphere at a tie", balls);
        let tie = self.trisector_tie(gates, parted[0]).ok_or_else(refused)?;
        let side = tie.rate(&self.scene.ball(leaving)).filter(|s| s.is_ne()).ok_or_else(refused)?;
        let nearest = self.extreme_touch(&tie, parted, Ordering::Less).ok_or_else(refused)?;
        let label = self.label_on_side(&tie, side, gates, nearest).ok_or_else(refused)?;
        Ok(TieExit::EndsAtParted { ball: nearest, label })
    }

    /// Of `balls` (on the circle of `tie`, each parting), the one whose s² is least (`Less`)
    /// or greatest (`Greater`); `None` when one is not on the circle or two have the same.
    fn extreme_touch(&self, tie: &TrisectorTie, balls: &[u32], want: Ordering) -> Option<u32> {
        let mut best: Option<(u32, CircleBall)> = None;
        for &x in balls {
            let ball = self.circle_ball(tie, x)?;
            let better = match &best {
                None => true,
                Some((_, b)) => match ball.cmp_touch(b) {
                    Ordering::Equal => return None,
                    order => order == want,
                },
            };
            if better {
                best = Some((x, ball));
            }
        }
        best.map(|(x, _)| x)
    }

    /// The vertex of `quad` (sorted) at its parted sphere `label`, found or made: made after
    /// checking that no ball reaches into its sphere and that every tied ball is clear of it
    /// under the perturbation ([`Tracer::parted_ties`]).
    pub(super) fn parted_vertex(&mut self, quad: [u32; 4], label: u32) -> Result<(u32, bool), Unmade> {
        let id = self.traced.vertices.len() as u32;
        let vacancy = match self.index.lookup(quad, label, &self.traced.vertices, &self.traced.spheres, id) {
            Ok(known) => return Ok((known, false)),
            Err(vacancy) => vacancy,
        };
        let unmade = |why| Unmade { near: Vec::new(), why };
        let tie = self.trisector_tie(omit(quad, 3), quad[3]).ok_or_else(|| unmade(NO_PARTING))?;
        let y = tie.point();
        let vertex = Vertex { balls: quad, center: [y.x, y.y, y.z], radius: y.w };
        let (empty, near) = vertex_emptiness(self.scene, &quad, y, self.extent);
        if !empty {
            return Err(Unmade { near, why: super::vertices::NOT_EMPTY });
        }
        let tied = self.parted_ties(&tie, quad, label, &near).map_err(|why| Unmade { near, why })?;
        let ties = NearTies::exactly_tied(tied);
        // The exact sphere of a double root has label 0.
        if !self.emptiness_is_proven(&vertex, 0, &ties, None) {
            self.traced.unproven.push(id);
        }
        self.index.fill(vacancy, id);
        self.traced.parted.push(id);
        // Marked as having a twin, so that no search takes a point of it for the only sphere
        // of its balls (`known_single`); its twin is never solved for (`trace`).
        self.record_vertex(vertex, label, true, true);
        self.note_ties(id, ties);
        Ok((id, true))
    }

    /// A parted sphere of a quadruple of `tie` (balls all touching one sphere exactly, sorted)
    /// that is a vertex, found or made: where tracing starts at a tie that has no first-order
    /// vertex ([`Tracer::entry_vertex_with`]), every tied ball's direction on one circle. A
    /// scan of all quadruples, made only there.
    pub(super) fn parted_vertex_of_tie(&mut self, tie: &[u32]) -> Option<(u32, bool)> {
        let mut labelled = quadruples(tie.len()).flat_map(|pick| (0..2).map(move |label| (pick, label)));
        labelled.find_map(|(pick, label)| self.parted_vertex(pick.map(|i| tie[i]), label).ok())
    }

    /// The balls of `near` (within rounding of the double sphere of `quad`) that touch it
    /// exactly, all clear of its parted sphere `label` under the perturbation; or why that
    /// sphere is no vertex: it does not part, a ball reaches in, one stays only just outside
    /// (which the edges from it do not order), or a tied ball is not clear of it.
    fn parted_ties(&self, tie: &TrisectorTie, quad: [u32; 4], label: u32, near: &[u32]) -> Result<Vec<u32>, &'static str> {
        let fourth = self.circle_ball(tie, quad[3]).ok_or(NO_PARTING)?;
        if !fourth.parts() {
            return Err(NO_PARTING);
        }
        let own = quad.map(|b| self.scene.ball(b));
        let own = [&own[0], &own[1], &own[2], &own[3]];
        let side_of = predicates::sides_of_tangent_sphere(own, 0).ok_or(NO_PARTING)?;
        let side = tie.side_of_label(label, own).ok_or(NO_PARTING)?;
        let mut tied = Vec::new();
        for &z in near {
            let ball = self.scene.ball(z);
            if side_of(&ball) != Some(Ordering::Equal) {
                return Err("a parted sphere a ball is within rounding of");
            }
            let clear = match tie.rate(&ball) {
                Some(Ordering::Equal) => self.circle_ball(tie, z).map(|z| z.gap_where_touches(&fourth)),
                Some(rate) => Some(crate::exact_sphere::times(rate, side)),
                None => None,
            };
            if clear != Some(Ordering::Greater) {
                return Err(REACHED_INTO);
            }
            tied.push(z);
        }
        Ok(tied)
    }

    /// The direction, in event space, that the edge in `slot` of parted vertex `v` leaves it
    /// by: towards the double sphere when the gap of the ball it leaves curves down there (it
    /// is clear between the two parted spheres), away from it otherwise.
    pub(super) fn parted_heading(&self, v: u32, slot: u8) -> Option<DVec4> {
        let (tie, side) = self.parted_side(v, slot)?;
        let leaving = self.circle_ball(&tie, self.traced.vertices[v as usize].balls[slot as usize])?;
        let away = match leaving.curve() {
            Ordering::Less => side.reverse(),
            _ => side,
        };
        Some(tie.tangent_f64() * if away == Ordering::Greater { 1.0 } else { -1.0 })
    }

    /// How the edge in `slot` of parted vertex `v` goes on: to the next parted sphere of a
    /// tied ball on its way, to the first first-order vertex of the tie at s = 0 when it runs
    /// inwards across it, to the twin parted sphere when nothing at s = 0 stops it, or out of
    /// the tie, every tied ball passed over.
    pub(super) fn leave_parted(&self, v: u32, slot: u8) -> Result<TieExit, Error> {
        let rec = self.traced.vertices[v as usize];
        let refused = || degenerate("an edge from a parted sphere", &rec.balls);
        let (tie, side) = self.parted_side(v, slot).ok_or_else(refused)?;
        let (gates, leaving) = (omit(rec.balls, slot), rec.balls[slot as usize]);
        let own = self.circle_ball(&tie, leaving).ok_or_else(refused)?;
        let inwards = own.curve() == Ordering::Less;
        let tied = self.ties.get(&v).map_or(&[][..], |t| &t[..]);
        let (mut off, mut on) = (Vec::new(), Vec::new());
        for &z in tied {
            match tie.rate(&self.scene.ball(z)).ok_or_else(refused)? {
                Ordering::Equal => on.push(z),
                _ => off.push(z),
            }
        }
        // The balls on the circle that the edge meets on its way: inwards, those clear outside
        // their parted spheres that lie nearer the tie than v's; outwards, those clear between
        // theirs that lie farther.
        let (curve, nearer) = if inwards { (Ordering::Greater, Ordering::Less) } else { (Ordering::Less, Ordering::Greater) };
        let mut met = Vec::new();
        for &z in &on {
            let ball = self.circle_ball(&tie, z).ok_or_else(refused)?;
            if ball.curve() == curve && ball.parts() {
                match ball.cmp_touch(&own) {
                    Ordering::Equal => return Err(refused()),
                    order if order == nearer => met.push(z),
                    _ => {}
                }
            }
        }
        if !met.is_empty() {
            let first = self.extreme_touch(&tie, &met, nearer.reverse()).ok_or_else(refused)?;
            let label = self.label_on_side(&tie, side, gates, first).ok_or_else(refused)?;
            return Ok(TieExit::EndsAtParted { ball: first, label });
        }
        if !inwards {
            on.push(leaving);
            return Ok(TieExit::Leaves { passed: off, along: on, searched: Vec::new() });
        }
        let Some(&first) = off.first() else {
            let label = 1 - u32::from(self.traced.spheres[v as usize]);
            return Ok(TieExit::EndsAtParted { ball: leaving, label });
        };
        let at = super::event_of(&rec);
        let mut best = first;
        for &x in &off[1..] {
            if self.enters_first(gates, best, x, at)? {
                best = x;
            }
        }
        Ok(TieExit::EndsAt(best))
    }

    /// The end of the edge in `slot` of parted vertex `v` that runs away from the double sphere
    /// and meets no ball on its way: where the gates' trisector is closed (an ellipse, or a
    /// circle about collinear centres, decided exactly), it comes round to the double sphere
    /// from the other side, and ends at the outermost parted sphere there of the balls on the
    /// circle that an arriving edge meets (the ball it left among them: with no other ball
    /// touching, the twin). Where the trisector is open it runs to infinity (`None`). Refused
    /// where a tied ball off the circle would meet it there: such a ball's gap changes sign at
    /// the tie, so it has another touch on a closed curve, which the search should have found.
    pub(super) fn parted_round_trip(&self, v: u32, slot: u8) -> Result<Option<(u32, u32)>, Error> {
        let rec = self.traced.vertices[v as usize];
        let (gates, leaving) = (omit(rec.balls, slot), rec.balls[slot as usize]);
        let g = gates.map(|b| self.scene.ball(b));
        let refused = || degenerate("an edge from a parted sphere round a closed trisector", &rec.balls);
        match predicates::vertexless_trisector([&g[0], &g[1], &g[2]]) {
            Some((_, false)) => return Ok(None),
            Some((_, true)) => {}
            None => return Err(refused()),
        }
        let (tie, side) = self.parted_side(v, slot).ok_or_else(refused)?;
        let tied = self.ties.get(&v).map_or(&[][..], |t| &t[..]);
        let mut meeting = Vec::new();
        for &z in tied.iter().chain([&leaving]) {
            let ball = self.circle_ball(&tie, z).ok_or_else(refused)?;
            if ball.meets_arriving_edge() {
                meeting.push(z);
            }
        }
        let outermost = self.extreme_touch(&tie, &meeting, Ordering::Greater).ok_or_else(refused)?;
        let label = self.label_on_side(&tie, side.reverse(), gates, outermost).ok_or_else(refused)?;
        Ok(Some((outermost, label)))
    }

    /// Where an edge arriving at a tie from outside (its search's end `quad`, of the gates and
    /// `hit`, failed its check) ends instead: at the outermost parted sphere, on the side it
    /// comes from, of the gates with a ball on their circle that their perturbed trisector
    /// meets there (its gap curving up, the ball reaching in at the tie itself). `None` when no
    /// such ball is among the balls within rounding of the end.
    pub(super) fn parted_arrival(&mut self, gates: [u32; 3], hit: &Hit, frame: &EdgeFrame, unmade: &Unmade) -> Result<Option<Joined>, Error> {
        if frame.is_far() {
            return Ok(None);
        }
        let candidates: Vec<u32> = unmade.near.iter().copied().chain([hit.ball]).filter(|k| !gates.contains(k)).collect();
        let Some(tie) = candidates.iter().find_map(|&z| self.trisector_tie(gates, z)) else { return Ok(None) };
        let meeting: Vec<u32> = candidates
            .iter()
            .copied()
            .filter(|&z| self.circle_ball(&tie, z).is_some_and(|b| b.meets_arriving_edge()))
            .collect();
        if meeting.is_empty() {
            return Ok(None);
        }
        let quad = sorted4([gates[0], gates[1], gates[2], hit.ball]);
        let refused = || degenerate("an edge arriving at a parted sphere", &quad);
        let outermost = self.extreme_touch(&tie, &meeting, Ordering::Greater).ok_or_else(refused)?;
        // The edge moves along ±T there (every trisector through the double sphere is tangent
        // to its balls' line); it comes from the side it moves away from.
        let motion = frame.motion_at(hit.touch.m);
        let cos = motion.dot(tie.tangent_f64()) / motion.length();
        if cos.is_nan() || cos.abs() <= 0.5 {
            return Err(refused());
        }
        let side = 0.0f64.total_cmp(&cos);
        let label = self.label_on_side(&tie, side, gates, outermost).ok_or_else(refused)?;
        let four = sorted4([gates[0], gates[1], gates[2], outermost]);
        let made = self.parted_vertex(four, label).map_err(|u| degenerate(u.why, &four))?;
        Ok(Some((outermost, four, made)))
    }
}

const NO_PARTING: &str = "a double sphere that does not part";
const REACHED_INTO: &str = "a parted sphere a tied ball reaches into under the perturbation";
