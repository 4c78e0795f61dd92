//! Regression tests from the fuzzer (`fuzz/`, target `build_check`). Each case is the decoded
//! ball set of a crash artifact, minimized by `fuzz/examples/decode.rs --minimize` (balls
//! removed while the failure stays), written as literals. The comment says what failed.
//!
//! The rule every case checks is the fuzz target's: `Diagram::build` either returns
//! `Error::Degenerate` (allowed for undecidable input) or a diagram that passes
//! `evd::check::check`. Cases the core still fails are `#[ignore]`d with the failure; run them
//! with `cargo test --release --test fuzz_regressions -- --ignored`.

mod common;

use common::*;
use evd::{Ball, Diagram, Error, Options};

/// Builds with `grid_cell`; `Degenerate` passes, any other error or a checker violation fails.
fn builds_valid_or_degenerate(balls: &[Ball], grid_cell: f64) {
    match Diagram::build(balls, &Options { grid_cell, ..Options::default() }) {
        Ok(d) => {
            if let Err(m) = evd::check::check(&d) {
                panic!(
                    "checker: {} violation(s):\n  {}\nballs: {}",
                    m.len(),
                    m.join("\n  "),
                    format_balls(balls)
                );
            }
        }
        Err(e @ Error::Degenerate { .. }) => eprintln!("note: {e}"),
        Err(e) => panic!("build failed: {e}\nballs: {}", format_balls(balls)),
    }
}

/// Builds and must succeed: for cases that were refused as degenerate before a fix. Returns
/// the diagram, which passed the checker.
fn builds_valid(balls: &[Ball]) -> Diagram {
    match Diagram::build(balls, &Options::default()) {
        Ok(d) => {
            if let Err(m) = evd::check::check(&d) {
                panic!("checker: {} violation(s):\n  {}\nballs: {}", m.len(), m.join("\n  "), format_balls(balls));
            }
            d
        }
        Err(e) => panic!("build failed: {e}\nballs: {}", format_balls(balls)),
    }
}

fn scaled(balls: &[Ball], s: f64) -> Vec<Ball> {
    balls.iter().map(|b| Ball::new(b.center.map(|c| c * s), b.radius * s)).collect()
}

// ------------------------------------------------------------------------------------------
// Scale: kind Scaled (a random set times 10^e). At 1e-6..1e-4 the core emits vertex-less Line
// edges where the same balls at unit scale have vertices.
// ------------------------------------------------------------------------------------------

/// crash-0a3da471 (kind Scaled, e = -6), 4 balls.
const SCALED_1E6_SMALL: [Ball; 4] = [
    Ball::new([-2.975829134331942e-6, 1.56470873314852e-6, 4.428721377235476e-7], 1.5657415645346143e-6),
    Ball::new([1.760744329471807e-6, -9.151650754759997e-7, -4.879705878451263e-6], 1.3048385998647534e-6),
    Ball::new([2.546236747721128e-6, -4.938881601234471e-6, -5.122885039109004e-7], 5.245806369012377e-7),
    Ball::new([-4.440719833236031e-6, -3.445513619257401e-8, 1.8152861760635552e-7], 1.1395922890513028e-6),
];

/// crash-1de402ec (kind Scaled, e = -5), 4 balls.
const SCALED_1E5_SMALL: [Ball; 4] = [
    Ball::new([-4.0526957752211996e-5, 1.845564742096291e-5, 4.118682156449545e-6], 9.075465895568178e-6),
    Ball::new([1.9285875009648477e-5, -3.2261280589008837e-6, 2.3213222995633897e-5], 1.3903841243165345e-5),
    Ball::new([-4.107644934342592e-6, -2.565732346104135e-5, 8.036623075011847e-6], 1.21988586584408e-5),
    Ball::new([-1.4834618858569517e-5, -4.5385980724617314e-5, -3.450814180675117e-5], 1.9603547908492914e-5),
];

#[test]
fn scaled_sets_are_valid_at_unit_scale() {
    // The same two sets blown up to unit size build and pass: the failures below depend on
    // the scale alone.
    builds_valid_or_degenerate(&scaled(&SCALED_1E6_SMALL, 1e6), 0.0);
    builds_valid_or_degenerate(&scaled(&SCALED_1E5_SMALL, 1e5), 0.0);
    // Also when brought to unit size by a power of two (an exact scaling).
    builds_valid_or_degenerate(&scaled(&SCALED_1E6_SMALL, 2f64.powi(20)), 0.0);
}

#[test]
fn scaled_1e_minus_6_four_balls() {
    // Passes since far frames order by height (3749f3f); before, the checker said:
    // edge 4 [0, 1, 2] Line: vertex-less, so the whole trisector, but ball 3 is closer
    // at its point [-2.39e-6, -4.16e-6, -2.01e-6] (by 7.28e-7); edge 5 [0, 2, 3] likewise.
    builds_valid_or_degenerate(&SCALED_1E6_SMALL, 0.0);
}

#[test]
fn scaled_1e_minus_5_four_balls() {
    // Passes since far frames order by height (3749f3f); before, the checker said: edge 4 [0, 1, 2] Line: vertex-less, ... ball 3 is closer ... (by 2.38e-5);
    // edges [0, 2, 3] and [1, 2, 3] likewise.
    builds_valid_or_degenerate(&SCALED_1E5_SMALL, 0.0);
}

// ------------------------------------------------------------------------------------------
// Near-duplicates: kind NearDuplicates (copies with one value moved by 1e-12..3e-12).
// ------------------------------------------------------------------------------------------

#[test]
fn near_duplicate_shifted_2e_minus_12() {
    // crash-428751f2, grid_cell 3.5. Balls 0 and 2 differ only by 2e-12 in z.
    // Passes since far frames order by height (3749f3f); before, the checker said:
    // edge 4 [0, 1, 2] Line: vertex-less, so the whole trisector, but ball 3 is closer
    // at its point [-4.2004, 0.5730, -0.2945] (distance 3.74, by 2.75e-2).
    let balls = [
        Ball::new([-1.2280581184348227, -2.2205110185060537, -0.29451430099140746], 0.3345626574890468),
        Ball::new([-4.662817177341385, 3.5347357791043805, -3.616419232905388], 0.7299275176710793),
        Ball::new([-1.2280581184348227, -2.2205110185060537, -0.2945143009934075], 0.3345626574890468),
        Ball::new([-3.555406417021535, -2.786015201327828, 3.288160709113038], 1.236297707833421),
    ];
    builds_valid_or_degenerate(&balls, 3.5);
    builds_valid_or_degenerate(&balls, 0.0);
}

#[test]
fn near_duplicate_nearly_internally_tangent_edgeless_face() {
    // crash-31bedeb7. Ball 3 is ball 2 moved by 1e-12 in x with a radius 1e-12 larger: internally
    // tangent up to rounding, and neither is hidden.
    // checker: face 3 [2, 3]: edge-less, so the whole bisector sheet, but ball 0 is closer at its
    // point [-36.54, 2.61, 1.91] (distance 38.8, by 7.36). Passes since near-duplicate events
    // are differenced directly (session 5), in the solver, the edge frame and the in-plane
    // tangent spheres.
    let balls = [
        Ball::new([-4.518905614310221, 1.2316588929604722, 0.659933094492696], 0.6521634296747449),
        Ball::new([-2.931654368767378, 3.5601800371822794, -4.491568661838732], 0.2919481918549427),
        Ball::new([2.421870059933548, 2.664382314134297, 1.4103051751666378], 0.1809834719475587),
        Ball::new([2.421870059934548, 2.664382314134297, 1.4103051751666378], 0.1809834719485587),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

#[test]
fn near_duplicate_line_on_an_ellipse() {
    // crash-23d03f54. Ball 2 is ball 1 moved by 3e-12 in x with radius +3e-12; ball 3 is ball 0
    // moved by -1e-12 in y.
    // checker: edge 1 [1, 2, 3] Line: the trisector of its gates is an ellipse (form 5.040e-3).
    // Passes since near-duplicate events are differenced directly (session 5).
    let balls = [
        Ball::new([4.614272378636427, 4.177281439646205, 4.4348177929834804], 0.36008342682898253),
        Ball::new([4.961122924743247, -2.0428023620931954, 0.3638884222705716], 0.16953763838613978),
        Ball::new([4.961122924746247, -2.0428023620931954, 0.3638884222705716], 0.16953763838913977),
        Ball::new([4.614272378636427, 4.1772814396452045, 4.4348177929834804], 0.36008342682898253),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

#[test]
fn near_duplicate_triple_closed_edge() {
    // crash-0480c768, minimized to 3 balls. Ball 2 contains balls 0 and 1 up to rounding
    // (|dc| = dr = 1e-12 and 2e-12); none is hidden.
    // checker, while balls were traced in input order: edge 0 [0, 1, 2] Closed: the trisector
    // of its gates does not cross their centre plane (no such edge). It passes since the tracer
    // numbers balls by position, which changed the order of its walks; nothing was fixed for it.
    let balls = [
        Ball::new([-3.83364595715575, 3.575826337218583, 3.8957121919698103], 1.8929590388480941),
        Ball::new([-3.83364595715475, 3.575826337218583, 3.89571219196781], 1.8929590388490942),
        Ball::new([-3.83364595715575, 3.575826337218583, 3.89571219196781], 1.892959038850094),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

#[test]
fn near_duplicate_triple_line_edge() {
    // crash-41f5522e, minimized to 4 balls, grid_cell 8.
    // checker: edge 0 [0, 1, 2] Line: vertex-less, so the whole trisector, but ball 3 is closer
    // at its point [2.47, -2.41, 2.00] (distance 8.84, by 2.59). Since session 5's near-duplicate
    // changes the build returns Degenerate instead (an edge frame far out, balls [0, 1, 2]).
    let balls = [
        Ball::new([-1.0242418984110149, 4.581368154866977, -4.987605646356111], 1.6436828511514239),
        Ball::new([-1.0242418984110149, 4.5813681548689775, -4.987605646354111], 1.6436828511514239),
        Ball::new([-1.0242418984100148, 4.5813681548689775, -4.987605646356111], 1.643682851152424),
        Ball::new([1.7600747167631035, 4.82915103620679, 1.3411526157107465], 1.0508228857537856),
    ];
    builds_valid_or_degenerate(&balls, 8.0);
}

// The four cases below come from a 150 s NearDuplicates run in session 5, minimized on the
// build before near-duplicate events were differenced directly (in the solver, the edge frame
// and the in-plane tangent spheres); each failed the checker there.

#[test]
fn near_duplicate_pair_line_edge_that_a_fourth_ball_reaches() {
    // Balls 0 and 1 differ by 1e-12 in z. checker: edge 0 [0, 1, 3] Line: vertex-less, so the
    // whole trisector, but ball 2 is closer at its point [-1.63, 0.0044, -0.80] (by 2.39e-1).
    let balls = [
        Ball::new([2.3579028060031018, 1.6646216342176379, -0.8045418108541016], 1.0796158749789089),
        Ball::new([2.3579028060031018, 1.6646216342176379, -0.8045418108531016], 1.0796158749789089),
        Ball::new([-2.5431432424582665, -4.171391369490683, 0.23297096928295868], 1.3969825829640234),
        Ball::new([1.7148924427464962, 1.396981430948384, -3.6855545636291245], 1.3888024342056686),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

#[test]
fn near_duplicate_pair_hyperbola_recorded_as_closed() {
    // Equal balls 0 and 1, 1e-12 apart in x: their bisector is a plane, which cuts the sheet
    // of (0, 2) in a hyperbola. checker: edge 0 [0, 1, 2] Closed: the trisector of its gates
    // is a hyperbola branch (form -5.173e-2).
    let balls = [
        Ball::new([2.0189620032040576, 3.148633044460862, 4.575048782677827], 1.948530059366524),
        Ball::new([2.0189620032050577, 3.148633044460862, 4.575048782677827], 1.948530059366524),
        Ball::new([4.950508110679943, 1.741807923154818, 4.826960775773017], 0.556782318521492),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

#[test]
fn near_duplicate_pair_edgeless_face_that_a_third_ball_reaches() {
    // Ball 1 is ball 0 moved by 3e-12 in x and -2e-12 in z, radius +3e-12. checker: face 0
    // [0, 1]: edge-less, so the whole bisector sheet, but ball 2 is closer at its point
    // [-82.3, -37.6, 18.1] (by 1.17e-1). Ball 0's region is a cone of half-angle 34° with its
    // apex 1e-12 from its centre, the face its boundary; the walks reach the face at the apex,
    // where no walk curve finds ball 2 (or ball 3). The balls have no vertex (checked with
    // 60-digit arithmetic: both tangent spheres have radius < -r_2). Passes since the probe
    // before calling a face edge-less also tries the balls that share a traced edge with
    // either ball: here every ray from ball 0 met its twin or nothing, and balls 2 and 3 are
    // beyond the reach of balls_near.
    let balls = [
        Ball::new([-3.4899183477756224, 3.0775710811839723, 0.775464364021136], 1.555730396193895),
        Ball::new([-3.4899183477726226, 3.0775710811839723, 0.7754643640191361], 1.5557303961968951),
        Ball::new([-3.1220584050730915, -1.8403832857794091, -3.783905671443102], 0.9012087595330456),
        Ball::new([1.575983240567444, 1.4652824110648952, -3.2684654232354173], 1.6176383173718119),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

#[test]
fn near_duplicate_pair_apart_from_the_first_ball_hyperbola_recorded_as_closed() {
    // Balls 0 and 2 differ by 3e-12 in y and 1e-12 in r; ball 1 is the other one. checker:
    // edge 0 [0, 1, 2] Closed: the trisector of its gates is a hyperbola branch (form -4.907e-2).
    let balls = [
        Ball::new([-1.9275432243261026, -0.15143879982992353, -3.0402435426521923], 1.5845504934010204),
        Ball::new([-1.348209363841729, 3.4619016928122246, -1.0487295538935126], 0.8884212971343419),
        Ball::new([-1.9275432243261026, -0.15143879982692354, -3.0402435426521923], 1.5845504934020205),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

/// Builds (no `Degenerate`), passes the checker, and has exactly the vertices `expected` (their
/// quadruples, found with 60-digit arithmetic over all quadruples: the valid tangent spheres
/// that no fifth ball reaches into).
fn builds_with_vertices(balls: &[Ball], expected: &[[u32; 4]]) {
    let d = Diagram::build(balls, &Options::default()).unwrap_or_else(|e| panic!("build failed: {e}"));
    if let Err(m) = evd::check::check(&d) {
        panic!("checker: {} violation(s):\n  {}", m.len(), m.join("\n  "));
    }
    let mut got: Vec<[u32; 4]> = d.vertices().iter().map(|v| v.balls).collect();
    got.sort_unstable();
    assert_eq!(got, expected);
}

#[test]
fn near_duplicate_pair_gives_twin_hull_triangles() {
    // Balls 2 and 3 are one ball moved by 3e-12 in x. The hull wrap, blind below 1e-9 of the
    // input's size, found both (1, 2, 0) and (1, 3, 0) near one normal, and both (1, 2, 4) and
    // (1, 3, 4) near another; the shadowed one of each pair was traced inward to a vertex that
    // is none, and the build stopped: Degenerate (an edge that ends at an already traced edge).
    let balls = [
        Ball::new([-2.5732779695469166, 1.3824689346192196, -2.2536631017766195], 1.7514182097146003),
        Ball::new([-2.016704162801485, -0.38802689421063885, -4.83700761914492], 0.870226971028889),
        Ball::new([-2.39507786457817, 2.768635380308041, -4.460273539896974], 0.8466525904757576),
        Ball::new([-2.3950778645751702, 2.768635380308041, -4.460273539896974], 0.8466525904757576),
        Ball::new([1.79633035330943, -1.312858694492396, 1.7205435456344915], 0.6770034894620782),
    ];
    builds_with_vertices(&balls, &[[0, 1, 2, 3], [0, 1, 3, 4]]);
}

#[test]
fn near_duplicate_pair_reaching_a_probed_sphere_by_2e_minus_14() {
    // Balls 2 and 4 are one ball moved by 3e-12 in x. The probe of the untraced triple (0, 1, 2)
    // found its in-plane sphere empty within the tolerance of the scene, though ball 4 reaches
    // into it by 2e-14, and traced it to (0, 1, 2, 3), no vertex: Degenerate (an edge that
    // ends at an already traced edge). Twins are now compared with each other directly.
    let balls = [
        Ball::new([-2.5732779695469166, 1.3824689346192196, -2.2536631017766195], 1.7514182097146003),
        Ball::new([-2.016704162801485, -0.38802689421063885, -4.83700761914492], 0.870226971028889),
        Ball::new([-2.39507786457817, 2.768635380308041, -4.460273539896974], 0.8466525904757576),
        Ball::new([-3.2938457486488124, 0.03200764117708221, -2.90967904427347], 1.5996667996499936),
        Ball::new([-2.3950778645751702, 2.768635380308041, -4.460273539896974], 0.8466525904757576),
    ];
    builds_with_vertices(&balls, &[[0, 1, 3, 4], [0, 2, 3, 4], [1, 2, 3, 4]]);
}

#[test]
fn nearly_internally_tangent_copies_have_no_closed_edge() {
    // Three copies of one ball within 3e-12, each nearly inside another (the corpus of
    // session 5). checker: edge 0 [0, 1, 2] Closed: the trisector of its gates does not cross
    // their centre plane (no such edge). 80-digit arithmetic agrees with the checker; the
    // tracer now asks exact arithmetic (exact_trisector.rs) before it records a vertex-less
    // edge, and records none.
    let balls = [
        Ball::new([-4.999999976716934, -2e-12, 4.999999999999966], 1.1184306342253754),
        Ball::new([-4.999999976716934, 0.0, 5.000000000001966], 1.1184306342253754),
        Ball::new([-4.999999976716934, 0.0, 4.999999999999966], 1.1184306342273753),
    ];
    builds_with_vertices(&balls, &[]);
    let d = Diagram::build(&balls, &Options::default()).unwrap();
    assert!(d.edges().is_empty(), "{:?}", d.edges());
}

// ------------------------------------------------------------------------------------------
// Exact grids: kind Grid05 (centres and radii on multiples of 0.5).
// ------------------------------------------------------------------------------------------

#[test]
fn grid05_four_balls_line_edge() {
    // crash-f0e94fb6, minimized to 4 balls.
    // Passes since the walk's edge search from a far face point orders by height too; before,
    // the checker said:
    // edge 4 [0, 1, 2] Line: vertex-less, so the whole trisector, but ball 3 is closer
    // at its point [14.37, -7.56, -7.62] (distance 14.7, by 3.53e-2).
    let balls = [
        Ball::new([3.5, -2.0, 3.0], 1.5),
        Ball::new([3.0, 3.0, -1.5], 2.0),
        Ball::new([4.0, -2.5, 3.0], 1.0),
        Ball::new([0.5, -1.5, -2.0], 1.5),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

#[test]
fn grid05_six_balls_line_edge() {
    // crash-934c6ce1 (a run restricted to six kinds), minimized to 6 balls.
    // Passes since far frames order by height (3749f3f); before, the checker said: edge 14 [0, 1, 2] Line: vertex-less, so the whole trisector, but ball 3 is closer
    // at its point [4.93, 1.01, -0.97] (distance 0.508, by 0.183).
    let balls = [
        Ball::new([4.0, 2.5, 0.0], 1.5),
        Ball::new([4.0, 0.0, 0.5], 1.5),
        Ball::new([3.5, -1.0, -0.5], 2.0),
        Ball::new([3.5, 0.0, -2.5], 2.0),
        Ball::new([-4.0, -3.5, 3.0], 2.0),
        Ball::new([-3.5, -1.0, -1.5], 1.0),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

// ------------------------------------------------------------------------------------------
// Zero radii mixed with balls: kind ZeroRadii.
// ------------------------------------------------------------------------------------------

#[test]
fn zero_radii_mixed_missing_face() {
    // crash-9cde7b89, minimized to 5 balls. Passes since the missing-face pass; before, the
    // checker said: pair [1, 4]: the point [-1.636, 1.098, 4.067] between them is nearer to them
    // (distance 9.44e-2) than to any other ball, but they share no face.
    let balls = [
        Ball::new([4.136951759096622, -0.12240485665698131, -1.6186805463729224], 0.0),
        Ball::new([-2.797899625372694, 0.5927209834530958, 3.5310411364809013], 1.2814678687467833),
        Ball::new([-1.0014279158284145, 1.1851160410032406, 4.015641452101487], 0.0),
        Ball::new([0.5325248454051943, 1.5160956078310228, 3.482180497174575], 1.6539394531057716),
        Ball::new([-1.5560486047642366, 1.1327533493192954, 4.103712079450695], 0.0),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

// ------------------------------------------------------------------------------------------
// Generic input: kinds Random and Grid001, from 400 random inputs per kind decoded by
// `fuzz/examples/decode.rs --stats` (about one input in 400 of each fails like this).
// ------------------------------------------------------------------------------------------

#[test]
fn random_five_balls_missing_face() {
    // Kind Random, 64 balls, minimized to 5. A closed edge [0, 1, 3] bounds face (1, 3) alone;
    // passes since the tracer walks from free bisector points of nearby pairs with no face
    // (missing_faces.rs). Before, the checker said: pair [1, 3]: the point [-4.844, 3.651, -3.064] between them is nearer to them
    // (distance 9.89e-2) than to any other ball, but they share no face.
    let balls = [
        Ball::new([-4.047318914226211, 1.5093605114695405, -3.930191993925397], 1.8902437765441267),
        Ball::new([-4.507196810904942, 4.9270960438586275, -1.522182602342804], 1.9305024242234408),
        Ball::new([-4.598114106629534, 2.997045174424957, -3.643048833085488], 0.4782495698685758),
        Ball::new([-4.967234987118882, 3.1867169586729354, -3.6255781754568863], 0.6402645664459226),
        Ball::new([-2.170177604437037, 4.11012775513932, -2.7127187948146836], 0.8206884512376691),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

#[test]
fn grid001_five_balls_missing_face() {
    // Kind Grid001, minimized to 5 balls.
    // checker, while balls were traced in input order: pair [1, 3]: the point [-0.440, 0.388,
    // -1.195] between them is nearer to them (distance 2.02) than to any other ball, but they
    // share no face. Their centres are farther apart than the missing-face pass looks
    // (r1 + r3 + 2 r_max). It passes since the tracer numbers balls by position: a walk from
    // another ball now finds the face. That reach of the missing-face pass is unchanged.
    let balls = [
        Ball::new([0.842, 2.525, -2.469], 0.232),
        Ball::new([0.86, 2.2520000000000002, -1.9100000000000001], 0.364),
        Ball::new([0.983, 3.748, -3.717], 1.793),
        Ball::new([-2.564, -2.656, -0.026000000000000002], 1.873),
        Ball::new([-3.47, -1.6540000000000001, 0.067], 0.862),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

// ------------------------------------------------------------------------------------------
// Huge finite coordinates (the first fuzz run, before negative values were kept to radii).
// ------------------------------------------------------------------------------------------

#[test]
fn huge_finite_coordinates() {
    // First fuzz run: kind Invalid then still wrote -1e300 into coordinates too (22 balls, two
    // of them with a coordinate -1e300). Rebuilt here with 5 balls. The input is valid by the
    // README (finite, radius >= 0), so evd must build a valid diagram or fail with an error
    // (any error: such a scene cannot be represented), not return a corrupt diagram.
    let balls = [
        Ball::new([1.197146867570108, 6.9907401900821275, 4.701300727713239], 1.4070142383888335),
        Ball::new([-1e300, 7.539751852840096, 0.513178230089395], 0.7635524409884789),
        Ball::new([0.9760773734242134, 9.634040581857414, -1e300], 1.4876380302610133),
        Ball::new([4.026306795358895, 6.115235701302126, 1.4699556354821641], 1.4202447438733954),
        Ball::new([4.29588865595106, 5.430273782279421, 1.4233327405847696], 1.4772035100900038),
    ];
    match Diagram::build(&balls, &Options::default()) {
        Ok(d) => {
            if let Err(m) = evd::check::check(&d) {
                panic!("checker: {} violation(s):\n  {}", m.len(), m.join("\n  "));
            }
        }
        Err(e) => eprintln!("note: rejected: {e}"),
    }
    // Beyond evd::MAX_MAGNITUDE the input is refused like a non-finite one.
    assert_eq!(Diagram::build(&balls, &Options::default()).err(), Some(evd::Error::NonFinite { index: 1 }));
}

#[test]
fn grid05_double_root_twins_keep_their_labels() {
    // Kind Grid05, 42 balls (random input r00561 of session 5), minimized to 4. The four balls
    // have one tangent sphere, a double root (discriminant exactly 0). The tracer, in its own
    // ball order, made it two vertices labelled 0 and 1; mapped back to input order, both were
    // solved again and both took the first of the two equal roots: checker, duplicate vertex:
    // 1 and 0 both have balls [0, 1, 2, 3] sphere 0.
    let balls = [
        Ball::new([2.5, -2.0, -2.0], 1.0),
        Ball::new([3.0, -1.0, -1.0], 2.0),
        Ball::new([2.5, -1.0, -2.5], 1.5),
        Ball::new([2.0, -2.0, -2.5], 1.5),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

#[test]
fn grid05_three_balls_hyperbola_recorded_as_closed() {
    // Kind Grid05, found by the CI fuzz run of session 4 (corpus replay, EVD_FUZZ_KINDS=Grid05).
    // checker: edge 0 [0, 1, 2] Closed: the trisector of its gates is a hyperbola branch
    // (form -6.794e-1). The same at grid_cell 0, 1.75 and 8, and on the session-start build.
    // The walk from a ball reached the edge 1.5e16 out, where the frame's κ came out +3.6e-33;
    // closedness is now judged where the trisector crosses the centres' plane.
    let balls = [
        Ball::new([-0.5, 0.0, -3.0], 0.5),
        Ball::new([0.5, -3.5, 0.5], 1.5),
        Ball::new([0.0, -4.0, 3.0], 1.0),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}


#[test]
fn grid05_touch_at_an_asymptote_is_no_vertex() {
    // Kind Grid05, random input 1038 of session 6 (33 balls). Edges met a ball at their conic's
    // asymptote: the ball and the gates have a common tangent plane, so their quadratic has a
    // root at infinity, rounded a hair ahead to 8e16 out, and the one finite sphere the solver
    // then gave was elsewhere, with six balls reaching into it: Degenerate, "a traced vertex
    // that is not empty". Such a touch is now refuted (predicates::sphere_confirms_touch).
    let balls = [
        Ball::new([3.0, -4.0, -3.0], 0.5),
        Ball::new([4.0, -1.5, 0.5], 0.0),
        Ball::new([4.0, -4.0, 1.5], 0.5),
        Ball::new([0.0, -1.0, 0.0], 2.0),
        Ball::new([1.0, -2.5, 0.0], 2.0),
        Ball::new([-4.0, -1.5, 1.0], 1.0),
        Ball::new([1.5, -3.5, -4.0], 0.5),
        Ball::new([-4.0, 2.0, 2.0], 1.0),
        Ball::new([-1.5, 3.0, -3.5], 1.0),
        Ball::new([0.5, 1.0, 0.5], 1.5),
        Ball::new([1.0, 2.0, 2.0], 1.5),
        Ball::new([0.5, 0.5, 0.0], 0.5),
        Ball::new([3.0, 2.5, -3.5], 1.0),
        Ball::new([-1.0, 4.0, 2.0], 0.0),
        Ball::new([0.5, -2.5, -0.5], 1.0),
        Ball::new([0.0, 4.0, 4.0], 2.0),
        Ball::new([0.0, -1.5, -4.0], 2.0),
        Ball::new([1.5, -3.0, 2.0], 0.0),
        Ball::new([-3.0, -2.0, 0.0], 2.0),
        Ball::new([0.0, 0.0, -0.5], 0.0),
        Ball::new([1.5, -2.0, 0.0], 0.5),
        Ball::new([-3.0, 0.5, -2.0], 0.5),
        Ball::new([3.0, 3.0, 3.5], 0.0),
        Ball::new([-4.0, -3.5, 1.0], 1.0),
        Ball::new([2.5, -3.5, -1.0], 1.0),
        Ball::new([-3.5, 0.0, -0.5], 1.0),
        Ball::new([1.0, -1.0, -2.0], 2.0),
        Ball::new([0.0, -2.5, 4.0], 0.0),
        Ball::new([1.0, -2.0, 0.0], 0.0),
        Ball::new([3.5, 0.5, 3.5], 1.5),
        Ball::new([0.0, 2.5, 3.0], 1.5),
        Ball::new([2.5, -1.5, 1.0], 1.0),
        Ball::new([-4.0, -3.0, -0.5], 1.5),
    ];
    builds_valid(&balls);
}

#[test]
fn grid05_twin_on_a_near_parabola() {
    // Kind Grid05, random input 3912 of session 6 (14 balls). The start ball's twin sphere was
    // given the parameter of another point of the edge: kappa was 2e-16 and eta(N, N) the
    // divisor. Degenerate, "a traced vertex that is not empty"; near parabolas now project
    // Euclidean-wise (EdgeFrame::touch_at).
    let balls = [
        Ball::new([2.5, 2.0, 0.0], 1.5),
        Ball::new([-1.0, -0.5, -3.0], 1.0),
        Ball::new([2.0, -0.5, -3.5], 2.0),
        Ball::new([-3.5, 4.0, -3.0], 0.5),
        Ball::new([1.5, -0.5, -3.0], 1.0),
        Ball::new([4.0, -3.5, -2.0], 1.0),
        Ball::new([-3.5, 0.0, -0.5], 1.0),
        Ball::new([3.5, -3.0, 3.0], 1.5),
        Ball::new([-1.5, -2.5, 3.0], 1.5),
        Ball::new([-1.5, 2.0, -3.0], 0.5),
        Ball::new([2.5, -2.5, -0.5], 2.0),
        Ball::new([0.5, 2.5, 3.0], 2.0),
        Ball::new([-2.0, 0.5, -3.5], 2.0),
    ];
    builds_valid(&balls);
}

#[test]
fn grid05_exact_parabola_is_not_closed() {
    // Kind Grid05, random input 1433 of session 6 (12 balls). An exact parabola came out as an
    // ellipse (kappa +2e-16), and the search walked on through infinity to a sphere two balls
    // reach into: Degenerate. kappa near zero now takes its sign from the exact form
    // (predicates::certified_kappa).
    let balls = [
        Ball::new([-2.5, -2.5, 3.5], 0.0),
        Ball::new([-1.5, 3.0, 0.0], 2.0),
        Ball::new([2.0, -3.0, -0.5], 0.0),
        Ball::new([3.0, 1.0, -3.5], 2.0),
        Ball::new([-4.0, -3.5, -2.0], 1.0),
        Ball::new([-2.0, 1.0, -1.5], 0.0),
        Ball::new([-0.5, 0.5, -1.5], 1.0),
        Ball::new([-4.0, 3.5, 2.0], 0.0),
        Ball::new([2.5, 3.5, 2.5], 2.0),
        Ball::new([-4.0, -2.0, -0.5], 0.5),
        Ball::new([4.0, -1.0, 1.0], 1.5),
        Ball::new([-1.0, -3.0, 3.0], 1.5),
    ];
    builds_valid(&balls);
}

#[test]
fn grid05_walk_reached_a_line_that_a_ball_reaches() {
    // Kind Grid05, random input r01542 of session 6, minimized from 32 balls to 4. Refused as
    // degenerate at the session start; after the tie rule it built with edge 0 [0, 1, 2] Line:
    // vertex-less, so the whole trisector, but ball 3 is closer at its point [-2.38, -4.41,
    // -55.38]. A walk reached the trisector far out and missed ball 3 there (the four balls
    // have a common tangent plane). A walk's vertex-less edge must now be empty where it
    // crosses the centres' plane, or the build is refused as degenerate.
    let balls = [
        Ball::new([3.5, 2.0, -2.5], 1.5),
        Ball::new([-0.5, 4.0, -3.5], 0.5),
        Ball::new([0.0, 4.0, -2.0], 2.0),
        Ball::new([2.0, -1.5, -4.0], 0.0),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

#[test]
fn grid05_vertex_at_infinity_made_finite_by_rounding() {
    // Kind Grid05, random input r02122 of session 6, minimized from 39 balls to 6. Refused as
    // degenerate at the session start; after the tie rule it built with vertex 3 [0, 2, 3, 4]
    // sphere 0, 1e16 out: ball 1 reaches into the exact sphere. The four balls have a common
    // tangent plane, so that root is at infinity; the solver's rounding made it finite.
    // Spheres beyond 1e9 extents are now asked exactly (predicates::far_sphere_is_at_infinity).
    let balls = [
        Ball::new([4.0, -4.0, -3.0], 1.0),
        Ball::new([-2.0, -2.0, -1.5], 0.0),
        Ball::new([-2.5, -1.0, -3.5], 0.5),
        Ball::new([-3.0, 1.0, -3.0], 2.0),
        Ball::new([-3.0, -4.0, -1.0], 0.0),
        Ball::new([0.5, 3.5, 2.0], 2.0),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

#[test]
fn grid05_parabola_with_a_second_in_plane_point_at_infinity() {
    // Kind Grid05, random input r03588 of session 6, minimized from 48 balls to 6. Refused as
    // degenerate at the session start; after the tie rule it built with edge 18 [1, 2, 4] Line:
    // vertex-less, so the whole trisector, but ball 5 is closer at its point [5.11, -1.92, 1.88]
    // (by 0.62). The trisector is an exact parabola: in one order of its balls the in-plane
    // quadratic's leading coefficient rounded to 1e-16 and gave a second probe point 3e16 out,
    // where the tolerance passed the sphere as empty. That coefficient now takes its sign from
    // the exact form (predicates::certified_conic_form).
    let balls = [
        Ball::new([0.0, 2.0, 4.0], 1.0),
        Ball::new([2.0, -0.5, 3.0], 1.0),
        Ball::new([1.5, -3.5, 3.0], 1.5),
        Ball::new([3.5, -1.5, 4.0], 0.0),
        Ball::new([4.0, 2.5, 2.5], 2.0),
        Ball::new([2.5, -0.5, 2.0], 1.0),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

#[test]
fn near_duplicate_triple_edgeless_face_after_twin_parameter_change() {
    // Kind NearDuplicates, random input r03181 of session 6, minimized to 4 balls: three copies
    // of one ball 1e-12 apart and a fourth ball. It passed at the session 6 start and failed
    // after the twin parameter of near parabolas was projected Euclidean-wise
    // (EdgeFrame::touch_at): face 0 [0, 1]: edge-less, so the whole bisector sheet, but ball 3
    // is closer. Since session 7 an edge-less face that a ball beats far out on its sheet is
    // refused (predicates::beats_pair_at_infinity).
    let balls = [
        Ball::new([-1.3669704858297473, -4.709636929617941, -3.5502876468629196], 0.35921674533289544),
        Ball::new([-1.3669704858287473, -4.709636929617941, -3.5502876468629196], 0.3592167453318954),
        Ball::new([-1.3669704858267473, -4.709636929617941, -3.5502876468629196], 0.3592167453308954),
        Ball::new([0.3371491584081978, -3.8679881030037677, -0.5654664628771213], 0.8247087297100488),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

/// Kind NearDuplicates, session 7: three copies of one ball 1e-12 apart (one of them 1e-12
/// larger, or moved along with its radius) and one other ball, minimized from random inputs
/// r01560, r03794 and r02611. Each built with a face called edge-less, so the whole bisector
/// sheet of two copies, where another ball is closer (by 4.1, 2.2 and 0.27): the sheet is a
/// needle half a degree wide, which the face walks miss. Such a face is now refused when a
/// ball beats its two balls far out on the sheet (predicates::beats_pair_at_infinity).
#[test]
fn near_duplicate_triples_with_needle_sheets_called_edge_less() {
    let cases = [
        [
            Ball::new([-1.4209410391190582, 1.1988767217387055, -4.145104167381433], 1.6299193811076516),
            Ball::new([-1.4209410391160582, 1.1988767217387055, -4.145104167383433], 1.6299193811106516),
            Ball::new([-1.4209410391190582, 1.1988767217387055, -4.145104167383433], 1.6299193811096515),
            Ball::new([-2.9561270249232563, -0.4693805132473834, -0.12226833756051736], 1.8596256190111429),
        ],
        [
            Ball::new([3.1468124639117843, -1.690395729009352, -2.1805503900286753], 0.7877386088432985),
            Ball::new([1.6219772821067666, -2.7631300490460466, 0.5952978576461767], 0.40984472530273486),
            Ball::new([3.1468124639117843, -1.690395729009352, -2.1805503900306755], 0.7877386088442985),
            Ball::new([3.1468124639117843, -1.690395729009352, -2.1805503900296754], 0.7877386088432985),
        ],
        [
            Ball::new([0.703296784452039, -2.474232301842659, -2.306926614700988], 0.29975991420937326),
            Ball::new([0.7032967844500391, -2.474232301842659, -2.306926614700988], 0.29975991421037324),
            Ball::new([0.7032967844530391, -2.474232301842659, -2.306926614700988], 0.29975991421037324),
            Ball::new([0.3062873049236199, -1.9794079388484664, 0.6167357734565195], 0.513902631270406),
        ],
    ];
    for balls in cases {
        builds_valid_or_degenerate(&balls, 0.0);
    }
}

/// Builds, passes the checker, and every vertex is exactly empty (no other ball reaches into
/// its sphere, decided on the input doubles), with the vertices' quadruples `expected`.
fn builds_exactly(balls: &[Ball], expected: &[[u32; 4]]) {
    let d = builds_valid(balls);
    let mut quads: Vec<[u32; 4]> = d.vertices().iter().map(|v| v.balls).collect();
    quads.sort_unstable();
    assert_eq!(quads, expected);
    for (i, v) in d.vertices().iter().enumerate() {
        let four = v.balls.map(|b| &balls[b as usize]);
        for (k, other) in balls.iter().enumerate().filter(|(k, _)| !v.balls.contains(&(*k as u32))) {
            let side = evd::predicates::side_of_tangent_sphere(four, d.vertex_sphere(i), other);
            assert_eq!(side, Some(std::cmp::Ordering::Less), "vertex {:?}: ball {k}", v.balls);
        }
    }
}

/// Kind NearDuplicates, session 7 (random inputs 1947 and r00114 of the 4,000-input set):
/// a ball with three or four copies 1e-12 apart, all of one radius, and other balls. Both were
/// refused ("a traced vertex that is not empty"): from the copies' tiny vertex, the edge of two
/// copies and a far ball took its plane from two long, nearly equal differences and went the
/// wrong way; and on the edge of three copies, a hyperbola that turns within 1e-12, the frame's
/// parameter kept no digit past the turn, so the far balls' touches were lost. The expected
/// quadruples are those of a brute force over all quadruples in 100-digit arithmetic (mpmath),
/// whose centres and radii agreed with the build's to the 13 digits printed.
#[test]
fn near_duplicate_clusters_whose_edges_went_the_wrong_way() {
    let four_copies = [
        Ball::new([1.048519288364477e0, 2.5591625611940394e-2, -3.0236021872119823e0], 1.0382443421751302e0),
        Ball::new([1.048519288364477e0, 2.5591625608940394e-2, -3.0236021872129824e0], 1.0382443421751302e0),
        Ball::new([3.6903029359928183e0, -1.904037665912801e0, -4.631684820075895e0], 1.0070022937407739e0),
        Ball::new([1.048519288364477e0, 2.5591625611940394e-2, -3.0236021872129824e0], 1.0382443421751302e0),
        Ball::new([1.048519288365477e0, 2.5591625611940394e-2, -3.0236021872129824e0], 1.0382443421751302e0),
    ];
    builds_exactly(&four_copies, &[[0, 1, 2, 4], [0, 1, 3, 4], [1, 2, 3, 4]]);
    let three_copies = [
        Ball::new([-4.696726527484819, -4.938732547425172, -4.726072145873703], 1.9784277712751641),
        Ball::new([-3.4675090603764724, -1.7082933383620222, -4.772107889248817], 1.8363861407358866),
        Ball::new([-3.4675090603764724, -1.7082933383620222, -4.772107889247817], 1.8363861407358866),
        Ball::new([-3.4675090603764724, -1.7082933383640222, -4.772107889248817], 1.8363861407358866),
        Ball::new([-1.5559361778174088, 1.4380277079068762, -0.031161817764282063], 1.9098307665877454),
    ];
    builds_exactly(&three_copies, &[[0, 1, 2, 3], [0, 2, 3, 4], [1, 2, 3, 4]]);
}

/// Kind NearDuplicates, session 7 (random input r01626, minimized from 60 balls to 6): three
/// copies of a ball 3e-12 apart, one of them 2e-12 larger, and three other balls. Refused at
/// the session start, it built, once the edge frames of copies kept their digits, with a
/// vertex-less Line of the three copies that a fourth ball cuts (by 0.37). Their trisector
/// crosses the plane of their centres at two points 2e-11 apart, near the centres: the in-plane
/// quadratic, measured from the sphere's radius t rather than from ball 0's event, had a
/// discriminant of 1e-24 that rounding made 1e-16 or negative, and its probe point was 5e-8
/// off. The expected quadruples are those of a 100-digit brute force.
#[test]
fn near_duplicate_triple_crossing_its_plane_at_a_near_double_root() {
    let balls = [
        Ball::new([-4.3283518840470725, 1.9424028494299677, -4.887043217416155], 1.5245522567612158),
        Ball::new([-4.052267640489706, -4.008169906498685, -0.5786446225415389], 1.8431913467491667),
        Ball::new([-4.052267640490706, -4.008169906498685, -0.5786446225415389], 1.8431913467491667),
        Ball::new([-4.3283518840470725, 1.9424028494269676, -4.887043217416155], 1.5245522567592158),
        Ball::new([-2.9699692117957333, 2.8026050877122985, -4.626729863313729], 1.9103593113006923),
        Ball::new([-4.328351884044072, 1.9424028494299677, -4.887043217416155], 1.5245522567592158),
    ];
    let expected = [[0, 1, 2, 3], [0, 1, 2, 3], [0, 1, 2, 4], [0, 1, 3, 4], [0, 1, 3, 4], [0, 3, 4, 5], [0, 3, 4, 5]];
    builds_exactly(&balls, &expected);
}

/// Kind NearDuplicates, session 7 (random input 1750): two pairs of equal copies moved 1e-12
/// along y, and a ball with a copy 3e-12 smaller inside it. A supporting plane with its normal
/// across y touches both copies of each pair, so the hull wrap's triangles of one copy and of
/// the other tie there; the spurious one led inward to a sphere that a copy reaches into by
/// 1.3e-13, and the build was refused. Triangles of balls with a copy are now ways in only, as
/// tied ones are. The expected quadruples are those of a 100-digit brute force.
#[test]
fn near_duplicate_pairs_tied_on_a_hull_plane() {
    let balls = [
        Ball::new([2.987384164447241e0, -3.9110924729839978e0, 2.4521461186770583e0], 1.0499972528613615e0),
        Ball::new([4.135229111306485e0, -2.819383210000054e0, 1.8166958681777103e0], 1.226686349255951e0),
        Ball::new([-4.419064699570616e0, -3.1774709349007315e0, -1.6258355182471682e0], 1.3724596524249e-1),
        Ball::new([-4.419064699570616e0, -3.1774709349017316e0, -1.6258355182471682e0], 1.3724596524249e-1),
        Ball::new([4.135229111306485e0, -2.819383210000054e0, 1.8166958681777103e0], 1.226686349252951e0),
        Ball::new([2.987384164447241e0, -3.911092472984998e0, 2.4521461186770583e0], 1.0499972528613615e0),
    ];
    builds_exactly(&balls, &[[0, 1, 2, 3], [0, 1, 3, 5]]);
}

/// Kind NearDuplicates, session 7 (random input 100): four copies of one ball, 1e-12 to 2e-12
/// apart, all of one radius: the Voronoi diagram of four points, one vertex (tangent radius
/// -1.5047, the copies overlap wholly) and four rays. Refused ("an edge frame far out"): on
/// the rays of three copies, hyperbolas whose apex is 1e-12 wide, the tangent is null to
/// within 1e-24 a unit out, and the normal form of the edge frame rounds to nothing. Such
/// frames are now ordered by height alone (EdgeFrame::height_only). The vertex is that of a
/// 100-digit brute force.
#[test]
fn four_copies_of_a_ball_build_their_one_vertex() {
    let balls = [
        Ball::new([5.634053458817352e-1, 8.751308266580775e-1, -4.830702940671928e0], 1.5046787028657473e0),
        Ball::new([5.634053458817352e-1, 8.751308266560776e-1, -4.830702940673929e0], 1.5046787028657473e0),
        Ball::new([5.634053458817352e-1, 8.751308266580775e-1, -4.830702940673929e0], 1.5046787028657473e0),
        Ball::new([5.634053458837351e-1, 8.751308266580775e-1, -4.830702940673929e0], 1.5046787028657473e0),
    ];
    builds_exactly(&balls, &[[0, 1, 2, 3]]);
}

/// Kind NearDuplicates, session 7 (random input r01288, minimized from 36 balls to 7): three
/// copies of a ball and four others. Once height-only frames let it build, the far point of
/// a hull triangle of a copy and two other balls, the twin's triangle at a normal where the
/// copies tie, found no touch and was recorded as a vertex-less Line that a fourth ball cuts.
/// Such triangles are ways in only, finding nothing included. The expected quadruples are
/// those of a 100-digit brute force.
#[test]
fn near_duplicate_copy_triangle_is_no_vertexless_line() {
    let balls = [
        Ball::new([-0.702052743130162, -4.01110545679229, 2.905806323335847], 1.538651733226744),
        Ball::new([-3.7332340059390434, -3.058181850463384, -3.5533138503425032], 1.2755116074418444),
        Ball::new([-0.702052743130162, -4.01110545679229, 2.905806323333847], 1.538651733226744),
        Ball::new([2.8767180256252516, -3.102931372733254, 4.494181828126587], 1.8721212089535926),
        Ball::new([3.301891590917066, 4.613738981440088, -1.194227979278284], 0.5736490579937048),
        Ball::new([4.351483952103216, -4.211645722972316, 2.062032724896606], 1.3323960851498162),
        Ball::new([-0.702052743128162, -4.01110545679229, 2.905806323333847], 1.538651733226744),
    ];
    let expected = [[0, 1, 2, 4], [0, 2, 3, 4], [0, 2, 3, 6], [0, 3, 5, 6], [1, 2, 4, 6], [1, 2, 5, 6], [1, 4, 5, 6], [2, 3, 4, 6], [3, 4, 5, 6]];
    builds_exactly(&balls, &expected);
}

/// Kind NearDuplicates, session 7 (random input 3117): four copies of a ball, one of them
/// (ball 3) 2e-12 larger and moved by 1e-12, which hides ball 0 and is nearly internally
/// tangent to ball 1 (their offset exceeds their radius difference by 6e-17). Refused ("every
/// walk curve on a face"): on the needle sheet of such a pair every walk curve's tangent is
/// null. The face is now taken as edge-less by that walk, which the end of the build confirms
/// or the other walks and probes correct. A 100-digit brute force finds no vertex.
#[test]
fn near_duplicates_whose_sheet_has_no_walk_curve() {
    let balls = [
        Ball::new([4.4706897920228855e-1, 2.7586019188553337e0, -4.831320541708863e0], 1.685996156923911e0),
        Ball::new([4.4706897919928856e-1, 2.7586019188553337e0, -4.831320541708863e0], 1.685996156923911e0),
        Ball::new([4.4706897919928856e-1, 2.7586019188553337e0, -4.831320541706863e0], 1.685996156923911e0),
        Ball::new([4.470689792012886e-1, 2.7586019188553337e0, -4.831320541708863e0], 1.685996156925911e0),
    ];
    builds_exactly(&balls, &[]);
}

#[test]
fn grid05_vertexless_line_beside_two_far_vertices() {
    // Kind Grid05, fresh random input s02802 of session 7, minimized to 4 balls; it failed the
    // same way on the session-start build. The four balls have two tangent spheres, both
    // empty and far out (t = 105 and 190, exactly), and the build gave 2 vertices, 2 Segment,
    // 4 Ray and 2 Line edges: edge 7 [0, 2, 3] Line: vertex-less, so the whole trisector, but
    // ball 1 is closer at its point [-25.0, -70.6, -116.8] (by 6.2e-5), between the two
    // vertices. The hull triangle's far sphere (t = 36) lay inside the vertices, and the
    // inward search found nothing; now the branch is searched outward too before it is
    // called vertex-less, and the two vertices' edges are all there is (6 edges).
    let balls = [
        Ball::new([0.5, -2.5, 0.0], 2.0),
        Ball::new([1.5, -3.5, -2.0], 0.0),
        Ball::new([-3.5, 1.5, -4.0], 0.0),
        Ball::new([4.0, -2.0, -3.5], 0.0),
    ];
    // Both tangent spheres of the four (100-digit arithmetic) are vertices.
    builds_exactly(&balls, &[[0, 1, 2, 3], [0, 1, 2, 3]]);
}

/// Kind NearDuplicates, session 8 (inputs 541 and 1541 of the 4,000-input set, minimized).
/// Both were refused ("a traced vertex that is not empty"). The first has three copies of a
/// ball on a line, 1e-12 apart; the second two copies 3e-12 apart. On an edge with a copy among
/// its gates, another copy's touch quadratic was measured from gate 0 and the frame's origin,
/// numbers 10¹² times its own offset: its roots kept no digit, a touch 1e-13 after the start
/// was lost, and the edge ended at a vertex that the lost copy reaches into. The quadratic is
/// now measured from the copy's own gate. The expected quadruples are a 100-digit brute force
/// over all quadruples (mpmath); quadruples of the three collinear copies have no trisector.
#[test]
fn near_duplicates_of_a_gate_touch_right_after_the_start() {
    let three_copies = [
        Ball::new([-3.7123533256252186e0, -3.640430023868879e0, -2.1053516379207693e0], 1.14701220757631e-1),
        Ball::new([-4.7417768426659457e-1, 8.002602857106604e-1, 2.7952328296342372e0], 1.1603100647361386e-1),
        Ball::new([4.04041272565453e0, 4.635892651848502e0, -2.545603996433552e0], 1.6274043076065798e0),
        Ball::new([-4.7417768426659457e-1, 8.002602857126604e-1, 2.7952328296342372e0], 1.1603100647361386e-1),
        Ball::new([3.505281756131028e0, -2.516805336480612e-1, 1.557939425048426e0], 1.728667529477768e0),
        Ball::new([-4.7417768426659457e-1, 8.002602857116604e-1, 2.7952328296342372e0], 1.1603100647361386e-1),
    ];
    builds_exactly(&three_copies, &[[0, 1, 4, 5], [0, 2, 3, 4], [0, 3, 4, 5]]);
    let two_copies = [
        Ball::new([2.775775514660629e0, 4.451319335319976e0, -1.65357216832009e0], 1.51557952674647e0),
        Ball::new([-2.6084321781745414e0, 2.33511170389084e0, 2.807477950835313e-2], 1.1730427480426846e0),
        Ball::new([3.107535744225201e0, 7.281344051986487e-1, 2.3509989282091226e0], 1.0748572116789297e0),
        Ball::new([-7.240355270770005e-1, 5.797057480394496e-1, -1.968895995667169e0], 2.256256550549096e-1),
        Ball::new([2.775775514663629e0, 4.451319335319976e0, -1.65357216832009e0], 1.51557952674647e0),
        Ball::new([3.2351558747252813e0, -4.640224196860477e0, -1.6869489551003736e0], 7.567579773007145e-1),
    ];
    let expected = [[0, 1, 2, 3], [0, 2, 3, 5], [0, 2, 4, 5], [0, 3, 4, 5], [0, 3, 4, 5], [1, 2, 3, 5]];
    builds_exactly(&two_copies, &expected);
}

/// Kind NearDuplicates, session 8 (input r00225 of the 4,000-input set, minimized to 5 balls;
/// the minimized set fails the same way on the session-start build, and the whole input was
/// refused there). Four copies of a small ball, 1e-12 to 2e-12 apart with radii up to 2e-12
/// larger, and a large ball. The vertices are right (a 100-digit brute force agrees on the
/// quadruples with ball 4; the copies' two inner spheres are 2e-9 apart), but up to session 9
/// the edge of copies 1, 2, 3 was two rays from those two spheres, where the checker finds ball
/// 4 closer far out both ways: the arc between the spheres is the edge, and the exact order of
/// the twins (`exact_twin.rs`) says so. The floating-point search from either sphere does not
/// see the other ahead; searched again the other way it meets a vertex that is not empty, and
/// the build is refused instead of returning the two rays.
#[test]
fn four_copies_whose_inner_edge_was_traced_as_two_rays() {
    let balls = [
        Ball::new([3.8593359949519908, -0.08482878065039294, -3.3050058046528488], 0.10186330414154443),
        Ball::new([3.8593359949519908, -0.08482878064939295, -3.3050058046528488], 0.10186330414154443),
        Ball::new([3.859335994953991, -0.08482878064839294, -3.3050058046528488], 0.10186330414354443),
        Ball::new([3.859335994952991, -0.08482878064839294, -3.3050058046528488], 0.10186330414254444),
        Ball::new([3.390781812440517, -1.0629001390752337, 0.22848271299011813], 1.3077271830653088),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

/// Kind NearDuplicates, found by `scripts/fuzz.sh` in session 10 (a libFuzzer-mutated input,
/// 50 balls, copies of a dozen balls 1e-12 to 3e-12 apart). The edge of balls 1, 17, 40 was two
/// rays from the twin spheres 24 and 25 of balls 1, 17, 22, 40, with ball 19 closer far out both
/// ways (the session-9 build fails the checker on it the same way); the twins' exact order puts
/// each ahead of the other, and the build is now refused.
#[test]
fn near_duplicates_whose_twin_edge_was_traced_as_two_rays() {
    let balls = [
    Ball::new([2.6042146500523966, 4.144819085840606, -2.7006289846435116], 0.8796627214658812),
    Ball::new([-0.8922889073883289, -4.693082033542632, 1.3740989855990833], 0.2060798795100432),
    Ball::new([1.9419125154494157, -3.3737829931925556, 4.185689810938417], 1.129537238492559),
    Ball::new([2.6042146500523966, 4.144819085840606, -2.7006289846445117], 0.8796627214688812),
    Ball::new([-0.8922889073903288, -4.693082033542632, 1.3740989855990833], 0.20607987950804318),
    Ball::new([1.6052230703622818, -3.8257424366917516, -4.976406396814076], 1.756013355095657),
    Ball::new([2.6042146500523966, 4.144819085840606, -2.7006289846435116], 0.8796627214658812),
    Ball::new([1.9419125154474157, -3.3737829931925556, 4.185689810938417], 1.1295372384935591),
    Ball::new([2.8603479144173445, 1.414516960435673, 1.659316430150751], 0.8851337304282535),
    Ball::new([1.9419125154464156, -3.3737829931925556, 4.185689810941417], 1.129537238492559),
    Ball::new([2.6042146500523966, 4.144819085840606, -2.7006289846445117], 0.8796627214668812),
    Ball::new([1.9419125154464156, -3.3737829931945558, 4.185689810938417], 1.129537238492559),
    Ball::new([2.8603479144173445, 1.414516960435673, 1.659316430150751], 0.8851337304282535),
    Ball::new([-1.1369073982388909, 0.8722664945698719, 3.9756350999455687], 1.9723955654394194),
    Ball::new([2.8603479144183446, 1.414516960435673, 1.659316430150751], 0.8851337304282535),
    Ball::new([1.605223070363282, -3.825742436688752, -4.976406396814076], 1.756013355096657),
    Ball::new([1.9419125154494157, -3.3737829931925556, 4.185689810938417], 1.129537238492559),
    Ball::new([-0.8922889073903288, -4.693082033543632, 1.3740989855990833], 0.20607987950804318),
    Ball::new([1.9419125154474157, -3.3737829931925556, 4.185689810938417], 1.1295372384935591),
    Ball::new([-1.1369073982408908, 0.8722664945698719, 3.9756350999455687], 1.9723955654424195),
    Ball::new([1.9419125154464156, -3.3737829931925556, 4.185689810939417], 1.129537238492559),
    Ball::new([1.6052230703622818, -3.825742436688752, -4.976406396814076], 1.756013355098657),
    Ball::new([-0.8922889073903288, -4.6930820335456325, 1.3740989855990833], 0.20607987950804318),
    Ball::new([2.6042146500523966, 4.144819085840606, -2.7006289846445117], 0.8796627214688812),
    Ball::new([2.6042146500523966, 4.144819085840606, -2.7006289846445117], 0.8796627214658812),
    Ball::new([1.605223070363282, -3.825742436688752, -4.976406396814076], 1.756013355096657),
    Ball::new([-0.8922889073903288, -4.693082033543632, 1.3740989855990833], 0.20607987950804318),
    Ball::new([-0.8922889073883289, -4.693082033542632, 1.3740989855990833], 0.20607987950804318),
    Ball::new([-1.1369073982408908, 0.8722664945698719, 3.9756350999455687], 1.9723955654394194),
    Ball::new([-0.8922889073903288, -4.693082033544632, 1.3740989855990833], 0.20607987950804318),
    Ball::new([1.6052230703622818, -3.825742436690752, -4.976406396814076], 1.756013355095657),
    Ball::new([1.6052230703622818, -3.825742436688752, -4.976406396814076], 1.7560133550976569),
    Ball::new([1.9419125154484156, -3.3737829931925556, 4.185689810938417], 1.129537238494559),
    Ball::new([1.6052230703642818, -3.825742436688752, -4.976406396814076], 1.756013355095657),
    Ball::new([2.8603479144173445, 1.414516960432673, 1.659316430150751], 0.8851337304272535),
    Ball::new([2.6042146500523966, 4.144819085840606, -2.700628984641512], 0.8796627214658812),
    Ball::new([2.8603479144173445, 1.414516960435673, 1.659316430150751], 0.8851337304272535),
    Ball::new([1.6052230703622818, -3.825742436688752, -4.976406396814076], 1.756013355095657),
    Ball::new([1.6052230703622818, -3.825742436688752, -4.9764063968120755], 1.756013355095657),
    Ball::new([-1.1369073982408908, 0.8722664945698719, 3.9756350999455687], 1.9723955654404195),
    Ball::new([-0.8922889073873288, -4.693082033542632, 1.3740989855990833], 0.20607987951104317),
    Ball::new([-1.1369073982388909, 0.8722664945698719, 3.9756350999455687], 1.9723955654394194),
    Ball::new([1.9419125154484156, -3.3737829931925556, 4.185689810938417], 1.129537238494559),
    Ball::new([-0.8922889073883289, -4.693082033542632, 1.3740989855990833], 0.20607987950804318),
    Ball::new([2.8603479144183446, 1.414516960435673, 1.659316430150751], 0.8851337304282535),
    Ball::new([1.6052230703622818, -3.825742436688752, -4.9764063968120755], 1.756013355095657),
    Ball::new([2.6042146500523966, 4.144819085839606, -2.7006289846445117], 0.8796627214658812),
    Ball::new([-1.1369073982408908, 0.8722664945668719, 3.9756350999455687], 1.9723955654394194),
    Ball::new([1.9419125154464156, -3.3737829931925556, 4.185689810938417], 1.129537238492559),
    Ball::new([-0.8922889073883289, -4.693082033542632, 1.3740989855990833], 0.2060798795100432),
    ];
    builds_valid_or_degenerate(&balls, 0.0);
}

/// Kind NearFlat, session 10 (input r02512 of the 4,000-input set): seven equal balls on two
/// parallel lines half a step apart, a strip of a sheet turned out of the coordinate planes and
/// rounded to 0.001, so not exactly flat. Found by the checker's stage 11 (edges that must
/// exist) when it was added: of the five lines of the strip's planar Delaunay triangles the
/// build has four; the one of balls 1, 2, 3 is missing with its face (1, 3), and the stages
/// before passed it. The session-9 build gives the same diagram. The hull of the thin strip is
/// not triangulated as its Delaunay triangles are, and the lines were found from hull triangles
/// only; the neighbourhoods of lines are now walked (`Tracer::complete_from_lines`).
#[test]
fn nearly_flat_strip_had_a_line_missing() {
    let balls = [
        Ball::new([0.0, 0.0, 0.0], 1.7),
        Ball::new([1.82, 1.592, 0.452], 1.7),
        Ball::new([4.152, 0.953, 0.0], 1.7),
        Ball::new([5.972, 2.545, 0.452], 1.7),
        Ball::new([8.304, 1.906, 0.0], 1.7),
        Ball::new([10.124, 3.498, 0.452], 1.7),
        Ball::new([12.456, 2.859, 0.0], 1.7),
    ];
    builds_valid(&balls);
}

/// Kind NearDuplicates, session 10 (input s03482 of the fresh 4,000-input set), found by the
/// checker's stage 11 when it was added: balls 0 and 2 are copies 3e-12 apart (two more copies
/// are hidden), and ball 3 pokes out of them. Ball 3 shares a face with ball 0 but none with
/// ball 2, and the trisector of 0, 2, 3 has free points but no edge. Its line (0, 3, 9) is
/// vertex-less, and the walk from lines (`Tracer::complete_from_lines`) now finds the rest.
#[test]
fn ball_beside_two_copies_had_a_face_missing() {
    let balls = [
    Ball::new([4.061188119658214, -2.2028810591290435, 4.825676568405289], 1.1385104696825015),
    Ball::new([3.452872570477254, 4.240259959195891, -0.3596657835632042], 0.670456267135656),
    Ball::new([4.0611881196572135, -2.2028810591290435, 4.825676568408289], 1.1385104696815014),
    Ball::new([4.141795972238061, -2.938228813887729, 4.821838206883568], 0.5815022873063758),
    Ball::new([0.7949991737440367, 2.7966719418255774, -2.489303022366686], 0.5128884208610194),
    Ball::new([4.0611881196572135, -2.2028810591290435, 4.825676568405289], 1.1385104696815014),
    Ball::new([-0.46954429516673457, 2.9365545471628742, 2.566565832731933], 0.8614142431276959),
    Ball::new([4.061188119659214, -2.2028810591290435, 4.825676568405289], 1.1385104696815014),
    Ball::new([-1.6660831577386803, 2.2173109186414175, 4.218826724073404], 1.0538692787650106),
    Ball::new([4.893532193378697, -0.8437368660021418, 1.1658106583444123], 1.8530168257896098),
    ];
    builds_valid(&balls);
}

/// Kind NearDuplicates, session 10 (input r03168 of the 4,000-input set, 9 balls), found by the
/// checker's stage 11: the trisector of balls 0, 5, 8 has a free point but no edge, and the
/// walk from lines does not reach it. Balls 0 and 8 are copies 1e-12 apart, and their bisector
/// cuts the face (0, 5) between its two rays: the edge (0, 5, 8) is a line, and the face (5, 8)
/// has no other edge. The twins' trisectors with their neighbours are probed now
/// (`tracer/twin_probes.rs`), which finds it.
#[test]
fn near_copies_miss_an_edge() {
    let balls = [
    Ball::new([1.0614255844769218, 0.7447110130605675, 0.6740730467376901], 1.5266881060678903),
    Ball::new([1.9316810366148784, -2.67129760178085, 1.9837422707316055], 0.29589034672938785),
    Ball::new([2.3865529394256404, -3.662012560178931, 3.7488793823936213], 0.16763815994357745),
    Ball::new([2.38655293942864, -3.662012560178931, 3.7488793823936213], 0.16763815994357745),
    Ball::new([1.9316810366148784, -2.67129760178085, 1.9837422707306054], 0.29589034672938785),
    Ball::new([-1.1825890902728786, -2.8352487039031358, -3.119381894926354], 1.8502036419036194),
    Ball::new([1.9316810366178785, -2.67129760178085, 1.9837422707306054], 0.29589034673238784),
    Ball::new([-1.1825890902728786, -2.8352487039031358, -3.119381894926354], 1.8502036419026193),
    Ball::new([1.0614255844769218, 0.7447110130615675, 0.6740730467376901], 1.5266881060678903),
    ];
    builds_valid(&balls);
}

/// Session 11: 23 balls around a far vertex of 1aon with half its atoms copied 1–2·10⁻¹² Å
/// along an axis or in radius (the balls within 3 Å of the vertex's four). The vertex, of
/// radius 4,604 Å, lies on the bisector of two copies, one a gate of an edge and the other the
/// ball that edge leaves; searched far out by height, the edge took its direction from heights
/// that lose the copies' offset and went the wrong way, to a vertex that the copy it left
/// reaches into ("a traced vertex that is not empty"). `HeightOrder::walking` asks the copies'
/// offset now.
#[test]
fn far_vertex_on_two_copies_bisector_walked_the_wrong_way() {
    let balls = [
        Ball::new([107.73, -65.85, -109.869], 1.7),
        Ball::new([107.73, -65.85, -109.86899999999811], 1.7),
        Ball::new([107.221, -64.726, -110.775], 1.7),
        Ball::new([107.221, -64.726, -110.775], 1.7000000000014388),
        Ball::new([108.237, -64.274, -111.768], 1.55),
        Ball::new([115.14, -59.298, -103.653], 1.7),
        Ball::new([115.14, -59.298, -103.6529999999981], 1.7),
        Ball::new([115.639, -59.492, -102.544], 1.52),
        Ball::new([111.715, -58.887, -105.417], 1.7),
        Ball::new([111.715, -58.887, -105.41700000000102], 1.7),
        Ball::new([111.286, -58.07, -106.618], 1.7),
        Ball::new([111.28599999999832, -58.07, -106.618], 1.7),
        Ball::new([111.546, -56.847, -106.63], 1.52),
        Ball::new([111.546, -56.847, -106.63], 1.5199999999985088),
        Ball::new([110.682, -58.652, -107.543], 1.52),
        Ball::new([115.817, -58.859, -104.718], 1.55),
        Ball::new([117.252, -58.543, -104.737], 1.7),
        Ball::new([117.252, -58.54299999999809, -104.737], 1.7),
        Ball::new([118.111, -59.283, -103.714], 1.7),
        Ball::new([118.11100000000191, -59.283, -103.714], 1.7),
        Ball::new([118.841, -58.608, -102.952], 1.52),
        Ball::new([117.452, -57.036, -104.586], 1.7),
        Ball::new([118.062, -60.53, -103.706], 1.52),
    ];
    builds_valid(&balls);
}

/// Session 22: 13 balls around a far vertex (4·10⁴ Å out) of haemoglobin with half its atoms
/// copied twice, each copy 1–2·10⁻¹² Å off along an axis or in radius (reduced by delta
/// debugging from the 672 balls within 16 Å of the vertex a build refused). The edge of ball 4
/// and two copies (9, 10) that leaves ball 0 at the far vertex of 0, 4, 9 and 10 is searched by
/// height. Copy 2 of the ball it leaves touches it at the start, 2.4·10⁻⁸ Å off in floating
/// point: the shadow of the start vertex, which copy 2 stays outside of, but passed over only
/// within a thousand offsets (2·10⁻⁹ Å) of it. Taken for the best touch, it displaced ball 8's
/// touch, which the search had met first; the exact order of copies then put the copies' far
/// touches before it, and the search ended at the sphere of 4, 5, 9 and 10, which ball 8
/// reaches into by 0.39 Å ("a traced vertex that is not empty"). The shadow's bound now has
/// 10⁻⁹ of the vertex's scale added, and such touches are passed over as they come. The
/// vertices are those of `scripts/perturbed-brute-force.py`. Before this, the whole set (13,096
/// balls) and 1aon copied so (147,130 balls) were refused.
#[test]
fn far_start_shadow_of_a_copy_taken_for_the_best_touch() {
    let balls = [
        Ball::new([-29.658, -8.823, -14.484], 1.55),
        Ball::new([-29.658, -8.823, -14.4839999999982], 1.55),
        Ball::new([-29.658, -8.823000000001969, -14.484], 1.55),
        Ball::new([-25.46, -11.215, -12.835], 1.55),
        Ball::new([-22.522, -0.9269999999980341, -25.62], 1.7),
        Ball::new([-21.947, 0.977, -25.418], 1.7),
        Ball::new([-16.728, -0.847, -29.837999999998118], 1.55),
        Ball::new([-16.727999999998097, -0.847, -29.838], 1.55),
        Ball::new([-25.073, -0.202, -19.53], 1.7),
        Ball::new([-26.116, 0.022, -20.15], 1.55),
        Ball::new([-26.116, 0.021999999998438872, -20.15], 1.55),
        Ball::new([-20.349, -4.906, -21.599], 1.55),
        Ball::new([-20.349, -4.906, -21.598999999998167], 1.55),
    ];
    let d = builds_valid(&balls);
    assert_eq!(vertex_quads(&d), vec![[0, 1, 2, 3], [0, 1, 3, 8], [0, 1, 8, 10], [0, 1, 9, 10], [0, 2, 3, 12], [0, 2, 4, 11], [0, 2, 11, 12], [0, 3, 8, 12], [0, 4, 9, 10], [0, 4, 10, 11], [0, 8, 10, 12], [0, 10, 11, 12], [1, 8, 9, 10], [2, 3, 7, 11], [2, 3, 11, 12], [2, 4, 7, 11], [3, 7, 11, 12], [4, 5, 6, 7], [4, 5, 6, 11], [4, 5, 8, 9], [4, 5, 8, 12], [4, 5, 11, 12], [4, 6, 7, 11], [4, 8, 9, 10], [4, 8, 10, 11], [4, 8, 11, 12], [5, 6, 7, 12], [5, 6, 11, 12], [5, 7, 8, 12], [6, 7, 11, 12], [8, 10, 11, 12]]);
}

/// Session 22: five atoms of crambin, two of them one unit in the last place apart in z (a
/// copy as the symmetry expansion of a structure makes them; reduced by delta debugging from
/// crambin with half its atoms so copied, 486 balls). The edge of ball 2 and the two copies
/// that leaves ball 0 is ordered by height over the plane of its gates' centres, whose normal
/// was (c₁ − c₀) × (c₂ − c₀): two long sides each rounded by as much as the short one between
/// the copies, so that the plane was turned at random. The edge, a ray, was walked the wrong
/// way, towards the ball it leaves, to a sphere that ball reaches into by 1.1 Å ("a traced
/// vertex that is not empty"). The normal is now taken with the short side, which copies
/// subtract exactly, as a factor. The two vertices are those of
/// `scripts/perturbed-brute-force.py`.
#[test]
fn height_order_of_copies_one_ulp_apart_takes_their_plane_from_their_offset() {
    let balls = [
        Ball::new([2.26, 11.349, -1.551], 1.7),
        Ball::new([4.971000000000001, 12.703, -3.176], 1.55),
        Ball::new([6.4, 13.233, -1.225], 1.7),
        Ball::new([5.485, 13.061, -0.382], 1.52),
        Ball::new([5.485, 13.061, -0.3820000000000001], 1.52),
    ];
    let d = builds_valid(&balls);
    assert_eq!(vertex_quads(&d), vec![[0, 1, 2, 4], [0, 2, 3, 4]]);
}

/// Three balls of a 0.5 grid (radii 2, 1 and 1.5) whose events span a plane tangent to the light
/// cone: the wrap takes them as a hull triangle, but their family of tangent spheres has no
/// real member of radius above -3, so no point is equidistant from them and no far sphere exists
/// at any radius. That was refused ("no empty far sphere on a hull triangle", 32 of 4,000
/// Grid05 fuzz inputs); the exact test that they have no trisector at all now skips the
/// triangle. The three alone: two faces and nothing else; in the 7-ball input they came from,
/// the vertices of the brute force.
#[test]
fn hull_triangle_of_balls_without_a_trisector_is_skipped() {
    let three = [
        Ball::new([3.0, 0.5, 0.5], 2.0),
        Ball::new([2.0, 1.5, 2.0], 1.0),
        Ball::new([4.0, 1.0, -1.0], 1.5),
    ];
    let (d, ..) = build_and_compare(&three);
    assert_eq!((d.vertices().len(), d.edges().len(), d.faces().len()), (0, 0, 2));
    let seven = [
        Ball::new([2.0, -0.5, 2.0], 1.0),
        three[0],
        three[1],
        Ball::new([1.0, -3.5, -3.0], 1.0),
        Ball::new([-2.5, -2.0, -2.0], 2.0),
        three[2],
        Ball::new([-2.5, -2.0, 1.0], 0.5),
    ];
    let (d, ..) = build_and_compare(&seven);
    assert_eq!(d.vertices().len(), 6);
}

/// Balls 0, 2, 3 and 4 (a 0.5 grid; ball 2 a point) have a common tangent plane: their
/// quadratic is exactly linear, and the floating-point solver's second root, its root at
/// infinity, came out 1.35·10¹⁶ Å away. The vertex was taken as having a twin there, the edge
/// of 2, 3 and 4 that leaves ball 0 was searched again towards it, and found the sphere of 1, 2,
/// 3 and 4, which ball 0 is 2.07 Å inside: refused as a traced vertex that is not empty. A root
/// beyond 10⁹ extents that is exactly at infinity is no twin now. Reduced from a Grid05 fuzz
/// input of 19 balls by delta debugging.
#[test]
fn root_at_infinity_is_no_twin() {
    let balls = [
        Ball::new([0.5, 2.5, -0.5], 2.0),
        Ball::new([2.0, 1.5, 1.0], 0.5),
        Ball::new([-2.0, 3.5, -2.5], 0.0),
        Ball::new([-2.0, 1.0, -2.5], 2.0),
        Ball::new([-2.5, 1.0, -2.5], 2.0),
    ];
    let (d, ..) = build_and_compare(&balls);
    assert_eq!(vertex_quads(&d), vec![[0, 1, 3, 4], [0, 2, 3, 4]]);
}

/// The closed edges of `d`'s gate triples, and how many of its balls have bounded regions.
fn closed_edge_gates_and_bounded(d: &Diagram) -> (Vec<[u32; 3]>, usize) {
    let closed = d.closed_edges().iter().map(|&e| d.edges()[e as usize].gates).collect();
    (closed, d.ball_info().iter().filter(|b| b.bounded()).count())
}

/// Three near duplicates in a row along x, all pairwise crossing (decided exactly: ball 1 is
/// 8.9e-28 Å² short of internal tangency with ball 0). Ball 1 is contained in neither other, so
/// its region is not empty; ball 2 beats it far out along −x and ball 0 everywhere else, so the
/// region is bounded, by a circle about the axis 1.7e-14 Å across. Three balls were never a
/// flat scene, and the general passes probe a trisector in the plane of its centres, which
/// collinear ones do not span: the face of balls 0 and 1 was called edge-less and refused.
/// Reduced from a NearDuplicates fuzz input of 7 balls by delta debugging.
#[test]
fn three_near_duplicates_in_a_row_bound_the_middle_one() {
    let balls = [
        Ball::new([4.437688923098541, 0.3455062600547336, 3.6507650333404804], 1.5209559712375635),
        Ball::new([4.437688923096541, 0.3455062600547336, 3.6507650333404804], 1.5209559712355636),
        Ball::new([4.437688923095541, 0.3455062600547336, 3.6507650333404804], 1.5209559712355636),
    ];
    let d = builds_valid(&balls);
    assert_eq!(closed_edge_gates_and_bounded(&d), (vec![[0, 1, 2]], 1));
    assert!(d.ball_info()[1].bounded());
    assert_eq!((d.vertices().len(), d.edges().len(), d.faces().len()), (0, 1, 3));
}

/// Balls 0, 1 and 3 are near duplicates in a row along x, as above, and ball 2 is a larger
/// ball 2.3 Å off. Ball 1 (1e-12 Å back along x, 1e-12 Å larger) is just short of containing
/// ball 0, and ball 3 (1e-12 Å on, as large) beats ball 0 far out along +x, so ball 0's region
/// is bounded, by the circle of 0, 1 and 3 about their axis (ball 2's spheres there, of
/// radius −0.82 Å, are nowhere near it); the face of 1 and 3 meets ball 2's in a line. The
/// probe in the plane of the centres found no point for the collinear triple, and the face of
/// 0 and 1 was refused as edge-less; collinear centres are probed in a plane through their
/// axis now. Reduced from a NearDuplicates fuzz input of 10 balls by delta debugging.
#[test]
fn near_duplicates_in_a_row_beside_another_ball_keep_their_circle() {
    let balls = [
        Ball::new([-4.202938160281765, -0.07853336645463926, 2.262771884812911], 0.8233787166602475),
        Ball::new([-4.202938160282765, -0.07853336645463926, 2.262771884812911], 0.8233787166612475),
        Ball::new([-4.505129006407255, 1.7797563695401761, 3.556507141367316], 1.2909063097032123),
        Ball::new([-4.202938160280765, -0.07853336645463926, 2.262771884812911], 0.8233787166602475),
    ];
    let d = builds_valid(&balls);
    assert_eq!(closed_edge_gates_and_bounded(&d), (vec![[0, 1, 3]], 1));
    assert!(d.ball_info()[0].bounded());
    let lines: Vec<[u32; 3]> = (0..d.edges().len()).filter(|&e| d.edge_kind(e) == evd::EdgeKind::Line).map(|e| d.edges()[e].gates).collect();
    assert_eq!(lines, vec![[1, 2, 3]]);
}

/// Balls 1, 3 and 4 are copies of one ball, offset by 1e-12 Å along y (1) and z (3) from ball
/// 4. The tangent planes of two copies and a far ball turn about the line to that ball by the
/// angles between the copies' offsets, so which copies a hull plane touches is decided 1e-13 Å
/// in front of it. The wrap's triangle of ball 2 with copies 1 and 4 had copy 3 in front, and
/// its replacement, of 2, 3 and 4 under the old normal, had copy 1 in front of every far
/// sphere tried: refused. The gate a twin reaches past is replaced by that twin now, and the
/// triangle of 1, 2 and 3 has an empty far sphere. The four vertices are those of a brute
/// force over all quadruples in 60-digit arithmetic (mpmath), whose centres and radii agreed
/// with the build's to 14 digits; the floating-point brute force calls all four degenerate.
/// Reduced from a NearDuplicates fuzz input of 12 balls by delta debugging.
#[test]
fn cluster_of_copies_hull_triangle_is_walked_to_its_twins() {
    let balls = [
        Ball::new([2.098189158337868, 1.789848039003096, -4.144361710452133], 0.959083646783236),
        Ball::new([2.092669664775072, -2.9484637623870853, 2.147586532331802], 0.09309604818942407),
        Ball::new([2.172213881224484, 2.7808051447311577, -0.5797141368698533], 0.6854411504389528),
        Ball::new([2.092669664775072, -2.948463762386085, 2.1475865323328023], 0.09309604818942407),
        Ball::new([2.092669664775072, -2.948463762386085, 2.147586532331802], 0.09309604818942407),
    ];
    builds_exactly(&balls, &[[0, 1, 2, 4], [0, 1, 3, 4], [0, 2, 3, 4], [1, 2, 3, 4]]);
}

/// Balls 0, 2 and 4 are copies of one ball (offsets of 1e-12 Å), and 1 and 3 of another. On
/// the edge of the three copies, a conic whose frame has no digits (κ ~ 10¹⁵), ball 1's second
/// touch and its twin 3's touch came out at one parameter, 2.5e-13 Å apart: the search took
/// ball 1's, whose sphere ball 3 reaches into, and the vertex was refused as not empty. Of two
/// touches within rounding of each other, the one whose sphere is empty comes first (the later
/// sphere holds the ball that touched first), and that one ends the edge now. The five
/// vertices are those of a brute force over all quadruples in 60-digit arithmetic (mpmath).
/// Reduced from a NearDuplicates fuzz input of 15 balls by delta debugging.
#[test]
fn touches_within_rounding_on_the_edge_of_three_copies_are_ordered_by_emptiness() {
    let balls = [
        Ball::new([2.1775739653324475, 2.609623245823915, -3.2434323615223715], 0.9518038961652318),
        Ball::new([-1.0133328426685595, 3.923271163015278, 1.760044089872653], 0.5089518067281846),
        Ball::new([2.1775739653324475, 2.609623245824915, -3.2434323615213714], 0.9518038961652318),
        Ball::new([-1.0133328426665595, 3.9232711630182777, 1.760044089872653], 0.5089518067301846),
        Ball::new([2.1775739653344477, 2.609623245824915, -3.2434323615223715], 0.9518038961672317),
    ];
    builds_exactly(&balls, &[[0, 1, 2, 3], [0, 1, 2, 4], [0, 1, 3, 4], [0, 2, 3, 4], [1, 2, 3, 4]]);
}

/// Twenty-eight equal balls of a 9×9×9 lattice block (spacing 3 Å, radius 1.5) jittered and
/// written to 0.001 Å. Balls 6, 7, 10, 13 and 21 lie exactly on one sphere, around the cell
/// centre (22.5, 1.5, 10.5), and the perturbation makes two vertices of the five there. The
/// search's vertex of the tie was one that a tied ball reaches into under the perturbation:
/// refused. Another ball's vertex with the edge's gates at the same point passes, and ends the
/// edge (`Tracer::end_beside`). Checked here: no ball is exactly inside any vertex's sphere,
/// and two vertices are of the tied five. (A brute force over all quadruples in 60-digit
/// arithmetic, mpmath, gave the same 101 vertices plus the other three quadruples of the tie;
/// the floating-point one misplaces two vertices 10⁴ Å out by 7e-9.) Reduced from the block by
/// delta debugging.
#[test]
fn jittered_lattice_tie_is_ended_at_the_vertex_the_perturbation_keeps() {
    let at = |x: f64, y: f64, z: f64| Ball::new([x, y, z], 1.5);
    let balls = [
        at(18.000, 18.001, 18.000),
        at(18.001, 18.000, 21.000),
        at(18.000, 17.999, 24.001),
        at(18.000, 21.000, -0.001),
        at(18.000, 21.001, 2.999),
        at(18.000, 21.000, 5.999),
        at(21.000, -0.001, 9.000),
        at(21.001, -0.001, 12.000),
        at(20.999, 2.999, 5.999),
        at(20.999, 2.999, 8.999),
        at(21.001, 3.000, 12.000),
        at(21.000, 2.999, 15.001),
        at(24.001, -0.001, 9.001),
        at(23.999, -0.001, 12.000),
        at(24.000, 0.001, 15.000),
        at(24.000, -0.000, 18.001),
        at(23.999, 0.001, 20.999),
        at(24.000, -0.001, 24.000),
        at(24.000, 3.001, 0.001),
        at(24.001, 3.000, 3.000),
        at(24.001, 3.000, 6.000),
        at(24.000, 3.000, 9.000),
        at(24.000, 3.000, 12.000),
        at(24.001, 3.001, 14.999),
        at(24.000, 3.000, 18.001),
        at(24.000, 3.001, 21.000),
        at(24.001, 3.001, 23.999),
        at(24.000, 6.000, 0.000),
    ];
    let d = builds_valid(&balls);
    assert_no_ball_inside_a_vertex(&d, &balls);
    let tied: Vec<[u32; 4]> = vertex_quads(&d).into_iter().filter(|q| q.iter().all(|b| [6, 7, 10, 13, 21].contains(b))).collect();
    assert_eq!((d.vertices().len(), tied.len()), (101, 2), "{tied:?}");
}

/// Kind NearDuplicates, session 17: copies of one ball 1e-12 to 3e-12 apart, whose vertices lie
/// within 1e-12 of each other inside the copies (tangent radius about minus theirs), where a
/// sphere centre rounded to 1e-15 keeps three digits of its distance to them. All three were
/// refused: "an edge that ends at an already traced edge" (the first two), "a traced vertex
/// that is not empty" (the third).
/// - Five equal copies: a copy 5e-17 outside the second vertex's sphere was taken to reach in,
///   its offset-based gap being off by 1e-15 with the rounding of the centre.
/// - Five copies, one vertex with two spheres: a copy close to it was put just ahead on an edge
///   leaving it, where its sphere lies beyond the vertex's twin sphere, also within 1e-12.
/// - Five copies and another ball: a close copy whose only sphere with the gates lies just
///   behind was searched for its other touch, which rounding made up.
/// The expected quadruples are those of a 60-digit brute force over all quadruples.
#[test]
fn near_duplicate_copies_whose_vertices_lie_within_their_offsets() {
    let equal_copies = [
        Ball::new([-4.087566305142522, 3.5280747712608282, -1.425951249753358], 1.6253436028611752),
        Ball::new([-4.087566305142522, 3.528074771263828, -1.425951249750358], 1.6253436028611752),
        Ball::new([-4.0875663051405215, 3.528074771263828, -1.425951249753358], 1.6253436028611752),
        Ball::new([-4.0875663051395215, 3.528074771263828, -1.425951249753358], 1.6253436028611752),
        Ball::new([-4.087566305142522, 3.528074771263828, -1.425951249751358], 1.6253436028611752),
    ];
    builds_exactly(&equal_copies, &[[0, 1, 2, 3], [0, 1, 2, 4]]);
    let copies_with_twin_vertex = [
        Ball::new([0.5650950191280266, 3.9147623951811656, 3.589726343414574], 0.48792307317012185),
        Ball::new([0.5650950191300266, 3.9147623951821657, 3.589726343414574], 0.48792307317212186),
        Ball::new([0.5650950191280266, 3.9147623951821657, 3.589726343414574], 0.4879230731711218),
        Ball::new([0.5650950191280266, 3.9147623951801656, 3.589726343414574], 0.48792307317012185),
        Ball::new([0.5650950191280266, 3.9147623951821657, 3.5897263434175737], 0.48792307317012185),
    ];
    builds_exactly(&copies_with_twin_vertex, &[[0, 1, 2, 3], [0, 1, 2, 3], [1, 2, 3, 4]]);
    let copies_and_a_ball = [
        Ball::new([-1.3327045018258883, -1.8392074630450272, 0.5029832316475495], 0.6685163256421145),
        Ball::new([-1.3327045018278882, -1.8392074630460273, 0.5029832316475495], 0.6685163256401145),
        Ball::new([-1.3327045018278882, -1.8392074630450272, 0.5029832316505496], 0.6685163256401145),
        Ball::new([-1.3327045018278882, -1.8392074630450272, 0.5029832316485495], 0.6685163256401145),
        Ball::new([-1.3327045018278882, -1.8392074630470272, 0.5029832316475495], 0.6685163256401145),
        Ball::new([-0.8888655363177236, -1.129774129863215, -0.718236919301031], 1.0054648873586007),
    ];
    builds_exactly(&copies_and_a_ball, &[[0, 1, 3, 4], [0, 2, 3, 4]]);
}

/// Kind NearDuplicates, session 17 (random input 1400, minimized from 15 balls to 6): three
/// copies of a ball and three others. The edge of two other balls and one copy meets the two
/// other copies, whose gaps along it are of the size of their offset: one touches it twice, at
/// tangent radii 5.24 and 2.04, before the other touches it once, at 2.90. Taken for twins
/// whose touches lie within their offset of each other, the two were ordered by whether the
/// first reaches into the second's sphere, which it had entered and left again; the edge ended
/// at a vertex whose edge was traced ("an edge that ends at an already traced edge"). The
/// expected quadruples are those of a 60-digit brute force.
#[test]
fn twins_of_a_gate_are_ordered_by_their_touches() {
    let balls = [
        Ball::new([1.1451458632931821, 1.700400435577631, -1.2186243895652682], 1.104389111950499),
        Ball::new([-1.4874258575578203, 1.0098233821679017, 0.07213580288975763], 1.640203913027157),
        Ball::new([-4.372502238834351, 0.9625548389135459, -0.5300668293853459], 0.8106450877852511),
        Ball::new([-4.372502238832351, 0.9625548389165459, -0.5300668293853459], 0.8106450877852511),
        Ball::new([-4.372502238834351, 0.9625548389165459, -0.5300668293853459], 0.8106450877852511),
        Ball::new([-1.8356950161377772, 4.5398626598984055, 3.52885024148895], 1.7711351524444214),
    ];
    let expected = [[0, 1, 2, 3], [0, 1, 3, 4], [0, 1, 4, 5], [0, 2, 3, 4], [1, 2, 3, 4], [1, 2, 4, 5], [1, 3, 4, 5], [1, 3, 4, 5]];
    builds_exactly(&balls, &expected);
}

/// Copies moved along one axis by 1e-12 to 3e-12 (session 17; a random set of 31 balls,
/// minimized to 9): three clusters of two or three copies and a ball. The hull triangle of two
/// copies of one cluster and a copy of another had no empty far sphere, nor had any triangle
/// with one of its balls replaced by a twin: the hull's own triangle there differs from it in
/// a copy of each cluster ("no empty far sphere on a hull triangle"). The expected quadruples
/// are those of a 60-digit brute force.
#[test]
fn hull_triangle_of_two_clusters_is_found_with_two_copies_replaced() {
    let balls = [
        Ball::new([4.0819129439034025, 3.9564510705830624, -4.84723059266037], 0.8937525939847613),
        Ball::new([2.6114069427676014, -2.9905524663349157, 4.428153797049706], 1.459586590539399),
        Ball::new([-4.104720291775131, -0.03260534152575367, 1.1589804956678948], 1.4619344959054275),
        Ball::new([-4.104720291775131, -0.03260534152575367, 1.1589804956668948], 1.4619344959054275),
        Ball::new([-4.104720291775131, -0.03260534152775367, 1.1589804956668948], 1.4619344959054275),
        Ball::new([2.6114069427676014, -2.9905524663329155, 4.428153797049706], 1.459586590539399),
        Ball::new([2.541388819773476, 1.447084065028065, 2.0525601750442304], 1.785480405970061),
        Ball::new([4.0819129439024024, 3.9564510705830624, -4.84723059265937], 0.8937525939847613),
        Ball::new([2.6114069427696016, -2.9905524663329155, 4.428153797049706], 1.459586590539399),
    ];
    let expected = [
        [0, 1, 4, 7],
        [0, 1, 6, 7],
        [0, 1, 6, 8],
        [0, 3, 4, 7],
        [1, 2, 4, 5],
        [1, 4, 5, 6],
        [1, 4, 6, 7],
        [1, 5, 6, 8],
        [2, 3, 4, 6],
        [2, 3, 6, 7],
        [2, 4, 5, 6],
        [3, 4, 6, 7],
    ];
    builds_exactly(&balls, &expected);
}

/// Copies moved along one axis (session 17; a random set of 40 balls, minimized to 5): three
/// equal copies on one line, 2e-12 and 1e-12 apart, and two other balls. The middle copy's
/// region is a slab between the outer two, which it keeps from sharing a face: the trisector of
/// the outer copies and a ball, probed because they are twins, crosses the plane of the centres
/// at a sphere the middle copy reaches into by 1e-24 (second order in the offsets, below what
/// the twins' comparison tells from a tie). The search from there ended at a sphere the middle
/// copy is inside, and the build was refused ("a traced vertex that is not empty"); such a
/// probe is now given up. The expected quadruples are those of a 60-digit brute force.
#[test]
fn probe_of_two_copies_with_a_third_between_them_is_given_up() {
    let balls = [
        Ball::new([-1.7660617062250306, -3.3553628578031556, -3.7528597237488057], 1.1094953394495022),
        Ball::new([-1.7660617062250306, -3.355362857801156, -3.7528597237488057], 1.1094953394495022),
        Ball::new([-2.063071025430383, -4.820111580912214, -3.6615918451204132], 1.7947945815874848),
        Ball::new([-2.8725263198877373, -4.318766818889164, -3.6609255828752856], 1.5418216780207321),
        Ball::new([-1.7660617062250306, -3.3553628578001558, -3.7528597237488057], 1.1094953394495022),
    ];
    builds_exactly(&balls, &[[0, 1, 2, 3], [0, 1, 2, 3], [1, 2, 3, 4], [1, 2, 3, 4]]);
}

/// Copies moved along one axis (session 17; a fresh random set of 44 balls, minimized to 5):
/// five equal copies of one ball, 1e-12 to 3e-12 apart. The first walk from a ball ended at a
/// sphere that a copy within rounding of it is exactly inside (by 4e-17), and the build was
/// refused ("a vertex a ball reaches into by less than rounding"); a first walk gives that
/// way in up now, as it gives up one a ball reaches into beyond rounding. The expected
/// quadruples are those of a 60-digit brute force.
#[test]
fn first_walk_gives_up_a_sphere_a_copy_is_exactly_inside() {
    let balls = [
        Ball::new([-4.395942097028314, 3.6316780295713595, -0.9715753096457966], 0.44708015177762384),
        Ball::new([-4.395942097030314, 3.6316780295693594, -0.9715753096457966], 0.44708015177762384),
        Ball::new([-4.395942097030314, 3.6316780295683597, -0.9715753096457966], 0.44708015177762384),
        Ball::new([-4.395942097027314, 3.6316780295713595, -0.9715753096457966], 0.44708015177762384),
        Ball::new([-4.395942097030314, 3.6316780295713595, -0.9715753096437967], 0.44708015177762384),
    ];
    builds_exactly(&balls, &[[0, 1, 2, 4], [0, 2, 3, 4]]);
}

/// Kind NearDuplicates, session 18 (random inputs 2363 and 1094 of a fresh 4,000-input set,
/// minimized to 4 and 5 balls): three copies of a ball moved along x and in radius by 1e-12, on
/// one line, and a ball far off (and in the second, a fourth copy moved in y). The middle copy
/// pokes out of the outer two by about 1e-16, and its region is a sliver around its centre,
/// bounded by the three copies' trisector: a circle about their axis about 1e-16 across, where
/// the probe's edge frame has no digits left. It was never recorded, and the build was refused
/// ("an edge-less face that a ball cuts far out"); such a circle is now recorded as a closed
/// vertex-less edge when every ball is clear of all of it, and exists by the exact predicate
/// of `exact_axis_circle.rs`. The vertices are those of a 100-digit brute force (none, and one).
#[test]
fn circle_of_three_copies_on_one_axis_below_rounding() {
    let three_copies = [
        Ball::new([0.9710716312214647, -0.6880580480851659, 4.015429083621884], 1.8856036719489002),
        Ball::new([0.7074911053052853, -1.2297464207094047, -4.9873901647391445], 0.4455924900278747),
        Ball::new([0.9710716312224646, -0.6880580480851659, 4.015429083621884], 1.8856036719479004),
        Ball::new([0.9710716312234646, -0.6880580480851659, 4.015429083621884], 1.8856036719489002),
    ];
    let four_copies = [
        Ball::new([-2.1235500365657902, -1.1935926896659774, 3.0117508176770453], 0.12229579801335459),
        Ball::new([-2.12355003656479, -1.1935926896659774, 3.0117508176770453], 0.1222957980123546),
        Ball::new([-2.12355003656379, -1.1935926896659774, 3.0117508176770453], 0.12229579801335459),
        Ball::new([-2.1235500365657902, -1.1935926896689775, 3.0117508176770453], 0.1222957980113546),
        Ball::new([1.5386350433204745, 0.8239353290498865, -4.9256300672715225], 1.5515154996304408),
    ];
    for (balls, circle, expected) in [(&three_copies[..], [0, 2, 3], &[][..]), (&four_copies[..], [0, 1, 2], &[[0, 2, 3, 4]][..])] {
        builds_exactly(balls, expected);
        let d = builds_valid(balls);
        let closed: Vec<[u32; 3]> =
            (0..d.edges().len()).filter(|&e| d.edge_kind(e) == evd::EdgeKind::Closed).map(|e| d.edges()[e].gates).collect();
        assert_eq!(closed, [circle]);
        let middle = circle[1] as usize;
        assert!(d.ball_info()[middle].bounded() && !d.ball_info()[middle].hidden(), "{:?}", d.ball_info()[middle]);
    }
}

/// Kind NearDuplicates, session 18 (random input 533 of a fresh 8,000-input set, minimized
/// from 20 balls to 6): a ball and a copy of it moved 2e-12 along x and 2e-12 smaller, a small
/// ball, and three others; one vertex. The line of the ball, the small one and a third is
/// unbounded both ways, and its hull triangle, as the wrap chose it, held the copy: a way in
/// only, whose inward search finding nothing was taken to say nothing. The line was never
/// recorded, and the small ball and the third lost their face, which the checker found (a free
/// point between them) in a diagram returned as valid. The vertex is that of a 100-digit brute
/// force.
#[test]
fn line_of_a_hull_triangle_with_a_copy_is_recorded() {
    let balls = [
        Ball::new([-2.789006941264728, 0.18391766148672417, 3.7326251350914426], 1.6191982251523165),
        Ball::new([-2.789006941262728, 0.18391766148672417, 3.7326251350914426], 1.6191982251503165),
        Ball::new([2.74685994273071, -0.029546131074073934, -0.7768069709101972], 1.076238553684072),
        Ball::new([0.5490364364411606, 0.49947688095891607, 3.8593556055231577], 0.22933031826635775),
        Ball::new([-4.529623700603799, 1.2635195957212277, -3.6434562470420992], 1.4568895656791971),
        Ball::new([-4.643512003048822, -4.398628258210073, 1.1046201447524149], 0.3642311520280701),
    ];
    builds_exactly(&balls, &[[0, 2, 4, 5]]);
    let d = builds_valid(&balls);
    assert!(d.faces().iter().any(|f| f.balls == [2, 3]), "faces {:?}", d.faces());
    let lines: Vec<[u32; 3]> = (0..d.edges().len()).filter(|&e| d.edge_kind(e) == evd::EdgeKind::Line).map(|e| d.edges()[e].gates).collect();
    assert_eq!(lines, [[0, 2, 3]]);
}

/// Kind NearDuplicates, session 18 (random inputs 1170 and 2136 of a fresh 4,000-input set,
/// minimized to 5 balls): four copies of a ball, 1e-12 to 3e-12 apart, and one ball 8 or 9 Å
/// away. From the copies' own vertex (tangent radius about minus theirs, 1e-11 from them) an
/// edge of three copies went to infinity: its frame's conic, made from that vertex's centre
/// to 1e-5 of its distance to them, missed the far ball's touch 25 Å out. The edge of the same
/// three from the vertex with the far ball, ordered by height, came back to the copies' vertex
/// and found its slot traced, and the build was refused ("an edge that ends at an already
/// traced edge"). Such an edge is searched again in the height order now. The expected
/// quadruples are those of a 100-digit brute force.
#[test]
fn edge_of_three_copies_from_their_own_vertex_meets_a_far_ball() {
    let copies_and_a_ball = [
        Ball::new([1.7563822604167036, -2.410188950793881, 4.850151625032593], 1.3513493530661695),
        Ball::new([1.7563822604167036, -2.410188950796881, 4.850151625032593], 1.3513493530641696),
        Ball::new([1.7563822604197037, -2.410188950793881, 4.850151625032593], 1.3513493530671696),
        Ball::new([1.7563822604167036, -2.410188950793881, 4.850151625035593], 1.3513493530641696),
        Ball::new([-2.436025795318826, 2.541525436951721, 0.40195632985129937], 1.5272675442649901),
    ];
    builds_exactly(&copies_and_a_ball, &[[0, 1, 2, 3], [0, 1, 2, 4], [0, 2, 3, 4]]);
    let a_ball_and_copies = [
        Ball::new([3.760779393615335, 4.474548086519839, -1.0279880003975017], 0.44074678098386716),
        Ball::new([-2.9705668432687493, -1.801643386408045, -2.8259670211925467], 0.015695487338338053),
        Ball::new([3.760779393612335, 4.474548086519839, -1.0279880003945017], 0.44074678098086717),
        Ball::new([3.760779393612335, 4.4745480865168386, -1.0279880003975017], 0.44074678098086717),
        Ball::new([3.760779393612335, 4.474548086519839, -1.0279880003975017], 0.4407467809828672),
    ];
    builds_exactly(&a_ball_and_copies, &[[0, 1, 2, 3], [0, 1, 3, 4], [0, 2, 3, 4], [1, 2, 3, 4]]);
}

/// Haemoglobin (4hhb) with half its atoms copied once, 1–2e-12 Å off in one coordinate or the
/// radius (session 18, seed 2; minimized from 6,839 balls to 6): an atom and its copy 1e-12 Å
/// apart in y, and four neighbours. The edge of a neighbour and the two copies, followed from
/// its vertex near them, ran to infinity past the vertex of the three with a fourth ball
/// 4·10⁴ Å out: the cone that bounds a far frame's arc was made in a plane taken from the two
/// long, nearly equal differences of the neighbour to the copies, which had turned by 10⁻³,
/// and it left that ball out. The edge from the far vertex came back to a traced slot, and
/// the build was refused ("an edge that ends at an already traced edge"). The plane is taken
/// from the copies' own difference now. The expected quadruples are those of a 100-digit
/// brute force.
#[test]
fn cone_of_an_edge_of_two_copies_keeps_a_far_ball() {
    let balls = [
        Ball::new([-18.563, -15.544, 0.54], 1.7),
        Ball::new([-29.658, -8.823, -14.484], 1.55),
        Ball::new([-22.522, -0.927, -25.62], 1.7),
        Ball::new([-25.073, -0.202, -19.53], 1.7),
        Ball::new([-26.116, 0.022, -20.15], 1.55),
        Ball::new([-26.116, 0.022000000000999997, -20.15], 1.55),
    ];
    builds_exactly(&balls, &[[0, 1, 2, 3], [0, 1, 3, 5], [1, 2, 3, 4], [1, 2, 4, 5], [1, 3, 4, 5], [2, 3, 4, 5]]);
}

/// Kind NearDuplicates, session 19 (random inputs 1679 and 3082 of the 4,000-input set of
/// session 18, minimized to 6 balls): two copies of one ball and four of another, 1e-12 to
/// 3e-12 apart. Leaving the vertex of a ball and three of the four copies, the edge of those
/// three copies ended, by its frame's order, at that vertex's own twin 7e-6 Å away, which a
/// fourth copy reaches into: the build was refused ("a traced vertex that is not empty"). The
/// twin is no vertex then, and the edge cannot pass it, so it ends at another ball's touch
/// before it; searched again without the start ball, it ends at the copies' own vertex 5 Å on.
/// The expected quadruples are those of a 100-digit brute force.
#[test]
fn edge_of_three_copies_ends_before_a_twin_a_copy_reaches_into() {
    let two_and_four_copies = [
        Ball::new([-2.8962732318743822, 0.9177697322730296, -3.938385417793304], 1.2588483051015336),
        Ball::new([-2.896273231877382, 0.9177697322720296, -3.938385417793304], 1.2588483050985335),
        Ball::new([1.1949713977013126, 3.0291614330288255, -0.980665321262703], 1.1545535801400049),
        Ball::new([1.1949713977043126, 3.0291614330288255, -0.980665321264703], 1.154553580143005),
        Ball::new([1.1949713977013126, 3.0291614330268253, -0.980665321264703], 1.1545535801400049),
        Ball::new([1.1949713977013126, 3.0291614330288255, -0.9806653212617029], 1.1545535801400049),
    ];
    builds_exactly(&two_and_four_copies, &[[0, 2, 3, 4], [0, 2, 3, 5], [0, 2, 4, 5], [0, 3, 4, 5], [2, 3, 4, 5]]);
    let four_and_two_copies = [
        Ball::new([-1.7906664553155824, 1.5739416422248542, -3.3253439897235566], 1.1033985755453906),
        Ball::new([-1.7906664553155824, 1.5739416422228543, -3.325343989725557], 1.1033985755453906),
        Ball::new([-1.7906664553155824, 1.5739416422218542, -3.325343989725557], 1.1033985755453906),
        Ball::new([-3.643828877470839, 3.3810380042853776, -3.11162760480162], 1.9820790180152374),
        Ball::new([-1.7906664553125824, 1.5739416422248542, -3.325343989725557], 1.1033985755483906),
        Ball::new([-3.643828877468839, 3.3810380042863777, -3.11162760480162], 1.9820790180172374),
    ];
    builds_exactly(&four_and_two_copies, &[[0, 1, 2, 4], [0, 1, 2, 5], [0, 1, 4, 5], [0, 2, 4, 5], [1, 2, 4, 5]]);
}

/// Kind NearDuplicates, session 19 (random input 2544 of the 4,000-input set of session 18,
/// minimized to 10 balls): four copies of a ball, two pairs of copies and two other balls.
/// An edge of three of the balls 0, 2, 4 and 6 ended, by its frame's order, at the fourth
/// one's touch, on a sphere of radius 64 that a copy of that ball reaches into, and the build
/// was refused ("a traced vertex that is not empty"). The edge cannot pass that touch, so it
/// ends before it: the touch is refuted and the edge searched again, until an end no ball
/// reaches into. The expected quadruples (one of them twice, with both its spheres) are those
/// of a 100-digit brute force. The second set (random input 7642 of the 8,000-input set,
/// minimized to 10 balls: five copies of each of two balls) needs five touches refuted on one
/// edge, one more than the first bound of four allowed.
#[test]
fn edge_ends_before_a_touch_a_copy_reaches_into() {
    let copies_and_others = [
        Ball::new([-2.30674292872895, -1.5478179199331388, 2.334365438309688], 1.7474379865093055),
        Ball::new([-3.5227879291462685, 2.899504527160328, -4.925661660706981], 1.0916978627328446),
        Ball::new([-3.5227879291452684, 2.899504527160328, -4.925661660706981], 1.0916978627328446),
        Ball::new([-3.009033041671889, -3.5306247463462848, -4.283607238130881], 0.40146943940673907),
        Ball::new([-2.30674292872995, -1.5478179199341389, 2.334365438309688], 1.7474379865083054),
        Ball::new([-2.958112722193792, -2.108897668443065, 0.6781809874819569], 0.6928668445619519),
        Ball::new([-2.30674292872995, -1.5478179199351387, 2.334365438309688], 1.7474379865083054),
        Ball::new([-2.30674292872995, -1.5478179199331388, 2.3343654383116883], 1.7474379865083054),
        Ball::new([-2.9581127221947923, -2.1088976684450653, 0.6781809874819569], 0.6928668445619519),
        Ball::new([-0.18883989252376576, 3.741873073428369, 4.3350093786224], 0.7719866099790513),
    ];
    let expected = [
        [0, 1, 2, 5], [0, 1, 2, 9], [0, 1, 4, 6], [0, 1, 4, 7], [0, 1, 5, 8], [0, 1, 6, 8], [0, 1, 7, 9],
        [0, 2, 3, 5], [0, 2, 3, 9], [0, 3, 5, 8], [0, 3, 6, 8], [0, 4, 6, 7], [0, 5, 6, 8], [0, 5, 6, 8],
        [1, 2, 3, 5], [1, 3, 5, 8], [1, 3, 6, 8], [1, 4, 6, 7],
    ];
    builds_exactly(&copies_and_others, &expected);
    let five_and_five_copies = [
        Ball::new([0.6543715802706398, -4.347793049659857, -2.3859102136632737], 0.8711145694107616),
        Ball::new([0.6543715802706398, -4.347793049661857, -2.3859102136632737], 0.8711145694107616),
        Ball::new([0.6543715802706398, -4.347793049660857, -2.3859102136632737], 0.8711145694107616),
        Ball::new([0.6543715802706398, -4.347793049658857, -2.385910213660274], 0.8711145694107616),
        Ball::new([-0.7067082790629042, 2.4372556120162914, -3.740647340397909], 0.9557488825615188),
        Ball::new([-0.7067082790629042, 2.437255612014291, -3.740647340400909], 0.9557488825615188),
        Ball::new([0.6543715802736398, -4.347793049658857, -2.3859102136632737], 0.8711145694137616),
        Ball::new([-0.7067082790599042, 2.4372556120162914, -3.740647340400909], 0.9557488825615188),
        Ball::new([-0.7067082790629042, 2.4372556120162914, -3.7406473403989087], 0.9557488825615188),
        Ball::new([-0.7067082790629042, 2.4372556120162914, -3.740647340400909], 0.9557488825635188),
    ];
    let expected = [
        [0, 2, 3, 6], [0, 2, 3, 9], [0, 2, 6, 9], [0, 3, 6, 9], [1, 2, 3, 6], [1, 2, 3, 9], [1, 2, 6, 9], [3, 4, 6, 9], [4, 6, 7, 9],
    ];
    builds_exactly(&five_and_five_copies, &expected);
}

/// Builds, passes the checker, and every vertex's emptiness is proven.
fn builds_proven(balls: &[Ball]) {
    let d = builds_valid(balls);
    assert!(!d.vertices().is_empty());
    assert_eq!(d.unproven_vertices(), &[] as &[u32], "vertices whose emptiness is not proven");
}

/// A NearDuplicates input: 23 copies of one ball, up to 3·10⁻¹² Å apart. Its 7 vertices are
/// each of four copies, where the contraction test proves nothing (three rows of the Jacobian
/// 10⁻¹² long); all 7 were unproven until their exact spheres were located instead
/// (`predicates::exactly_located_sphere`).
#[test]
fn near_duplicates_vertices_of_four_copies_are_proven() {
    let balls = [
        Ball::new([4.383540543467344, 4.036820858977196, -3.2412251950011695], 1.1151353561868256),
        Ball::new([4.383540543467344, 4.036820858977196, -3.2412251950011695], 1.1151353561888255),
        Ball::new([4.383540543465344, 4.036820858977196, -3.2412251949991693], 1.1151353561868256),
        Ball::new([4.383540543465344, 4.036820858974195, -3.2412251950011695], 1.1151353561868256),
        Ball::new([4.383540543468344, 4.036820858977196, -3.2412251950011695], 1.1151353561868256),
        Ball::new([4.383540543465344, 4.036820858977196, -3.2412251949991693], 1.1151353561868256),
        Ball::new([4.383540543465344, 4.036820858977196, -3.2412251949981696], 1.1151353561868256),
        Ball::new([4.383540543466344, 4.036820858977196, -3.2412251950011695], 1.1151353561868256),
        Ball::new([4.383540543466344, 4.036820858977196, -3.2412251950011695], 1.1151353561878257),
        Ball::new([4.383540543465344, 4.036820858977196, -3.2412251950001694], 1.1151353561868256),
        Ball::new([4.383540543465344, 4.036820858974195, -3.2412251950011695], 1.1151353561868256),
        Ball::new([4.383540543466344, 4.036820858977196, -3.2412251950011695], 1.1151353561878257),
        Ball::new([4.383540543465344, 4.036820858977196, -3.2412251949991693], 1.1151353561868256),
        Ball::new([4.383540543466344, 4.036820858977196, -3.2412251950011695], 1.1151353561868256),
        Ball::new([4.383540543465344, 4.036820858974195, -3.2412251950011695], 1.1151353561868256),
        Ball::new([4.383540543467344, 4.036820858977196, -3.2412251950011695], 1.1151353561868256),
        Ball::new([4.383540543465344, 4.036820858977196, -3.2412251949981696], 1.1151353561868256),
        Ball::new([4.383540543465344, 4.036820858977196, -3.2412251950001694], 1.1151353561868256),
        Ball::new([4.383540543467344, 4.036820858977196, -3.2412251950011695], 1.1151353561888255),
        Ball::new([4.383540543465344, 4.036820858977196, -3.2412251949991693], 1.1151353561868256),
        Ball::new([4.383540543465344, 4.036820858977196, -3.2412251950011695], 1.1151353561868256),
        Ball::new([4.383540543465344, 4.0368208589751955, -3.2412251950011695], 1.1151353561868256),
        Ball::new([4.383540543465344, 4.036820858974195, -3.2412251950011695], 1.1151353561868256),
    ];
    builds_proven(&balls);
}

/// A NearFlat input: 27 equal balls of a jittered sheet. One hull vertex, of four nearly
/// collinear balls far out, has a floating-point sphere off by more than the band of the
/// emptiness test (1.6 tolerances, found with the exact sphere); it was unproven until the
/// balls in a wider band were decided by the exact sphere (`Tracer::wider_band_is_clear`).
#[test]
fn near_flat_far_vertex_off_by_more_than_the_band_is_proven() {
    let balls = [
        Ball::new([-5.196, 5.305, 7.15], 1.7),
        Ball::new([-6.228, 2.066, 2.454], 1.7),
        Ball::new([-6.296, 1.932, 2.257], 1.7),
        Ball::new([-5.64, 6.792, 9.236], 1.7),
        Ball::new([-7.095, 3.212, 4.018], 1.7),
        Ball::new([-8.782, 2.049, 2.228], 1.7),
        Ball::new([-0.225, 3.349, 4.755], 1.7),
        Ball::new([-3.09, 0.976, 1.148], 1.7),
        Ball::new([-9.914, 2.501, 2.783], 1.7),
        Ball::new([-11.493, 7.036, 9.122], 1.7),
        Ball::new([-0.974, 5.197, 7.33], 1.7),
        Ball::new([-8.747, 7.226, 9.608], 1.7),
        Ball::new([-5.175, 7.008, 9.579], 1.7),
        Ball::new([-9.498, 5.305, 6.811], 1.7),
        Ball::new([-4.008, 5.794, 7.941], 1.7),
        Ball::new([-8.127, 2.004, 2.215], 1.7),
        Ball::new([-6.95, 1.222, 1.193], 1.7),
        Ball::new([-10.189, 4.631, 5.797], 1.7),
        Ball::new([-10.121, 2.124, 2.23], 1.7),
        Ball::new([-9.114, 5.211, 6.708], 1.7),
        Ball::new([-1.941, 1.989, 2.681], 1.7),
        Ball::new([-0.171, 3.49, 4.96], 1.7),
        Ball::new([-8.726, 5.792, 7.566], 1.7),
        Ball::new([-7.784, 4.219, 5.399], 1.7),
        Ball::new([-4.648, 2.932, 3.813], 1.7),
        Ball::new([-3.995, 6.285, 8.642], 1.7),
        Ball::new([-6.699, 3.92, 5.059], 1.7),
    ];
    builds_proven(&balls);
}

/// Session 23, found by the fuzz kind `UlpCopies` (copies a few units in the last place apart,
/// as a crystal's symmetry expansion makes them): the walk that enters a component reached the
/// trisector of three copies at their own centre, where the edge frame's parameters keep no
/// digit, searched it both ways, met nothing, and recorded it as a vertex-less line; but a ball
/// 25 Å out cuts that line, and the vertex there was traced too (a diagram returned as valid
/// that the checker refuses: "vertex-less, so the whole trisector, but ball 0 is closer"). The
/// walk, and the probe of a trisector of three copies (`Tracer::probe_trisector`, the last
/// case), now search such an edge again in the height order that the tracer uses for copies
/// seen from within their cluster (`search::confirmed_touch_either_way`). The vertices are
/// those of `scripts/perturbed-brute-force.py`; 4 of 4,000 and 3 of 8,000 inputs of the kind
/// failed so.
#[test]
fn walk_along_three_copies_a_few_ulps_apart_meets_the_ball_that_cuts_their_line() {
    let one_and_three_copies = [
        Ball::new([3.68691992258462, 2.9678697346048724, -1.093367000701929], 1.0707195947089676),
        Ball::new([0.6777556541416576, -3.3280351816511113, -1.977016599861893], 1.778050239327198),
        Ball::new([0.6777556541416576, -3.3280351816511136, -1.9770165998618938], 1.778050239327198),
        Ball::new([0.677755654141658, -3.328035181651114, -1.9770165998618938], 1.778050239327198),
    ];
    let d = builds_valid(&one_and_three_copies);
    assert_eq!(vertex_quads(&d), vec![[0, 1, 2, 3]]);
    let five_and_four_copies = [
        Ball::new([0.982799954486949, 0.9675606097756839, 3.832508803155445], 0.22474975046884893),
        Ball::new([0.982799954486949, 0.967560609775684, 3.832508803155445], 0.22474975046884885),
        Ball::new([0.982799954486949, 0.9675606097756836, 3.832508803155445], 0.22474975046884904),
        Ball::new([-0.43964236683203417, 0.5525711896707275, -1.1767889415473274], 0.12435046841279562),
        Ball::new([0.9827999544869489, 0.9675606097756839, 3.832508803155445], 0.22474975046884893),
        Ball::new([-0.43964236683203417, 0.5525711896707278, -1.176788941547327], 0.12435046841279561),
        Ball::new([-0.43964236683203417, 0.5525711896707275, -1.1767889415473258], 0.12435046841279557),
        Ball::new([-0.43964236683203417, 0.5525711896707275, -1.1767889415473265], 0.12435046841279562),
        Ball::new([0.9827999544869487, 0.9675606097756839, 3.832508803155445], 0.22474975046884885),
    ];
    let d = builds_valid(&five_and_four_copies);
    let expected = [[0, 1, 4, 6], [0, 1, 5, 6], [0, 2, 3, 5], [0, 2, 4, 6], [0, 2, 5, 6], [1, 4, 5, 6], [2, 3, 5, 7], [2, 4, 6, 8], [2, 5, 6, 7], [4, 5, 6, 8]];
    assert_eq!(vertex_quads(&d), expected.to_vec());
    let probed_copies_and_one = [
        Ball::new([-0.5580271024993877, -1.413204423423986, -0.9106384199397057], 1.3338348610538588),
        Ball::new([-0.5580271024993877, -1.4132044234239856, -0.9106384199397061], 1.3338348610538588),
        Ball::new([-0.5580271024993877, -1.413204423423986, -0.9106384199397058], 1.3338348610538588),
        Ball::new([2.439372850503023, 2.229428310919329, 0.20030226652902972], 0.6083779797722599),
    ];
    let d = builds_valid(&probed_copies_and_one);
    assert_eq!(vertex_quads(&d), vec![[0, 1, 2, 3]]);
}

/// Session 23, Grid05 fuzz inputs (balls on a 0.5 grid, radii in steps of 0.5): the first walk
/// from a ball ran along a face to a point 5·10¹⁵ Å out, where it met the trisector of balls 0,
/// 1 and 2 by rounding, searched that edge from there, found nothing, and took it for a
/// vertex-less edge; the check that its point in the plane of their centres is empty refused
/// the build (ball 3 reaches into it). Such a walk's way in is now given up, as one that ends
/// at a sphere a ball reaches into is, and the later passes find the diagram: four balls with
/// no vertex, and the ten-ball input it was reduced from, whose vertices (a five-ball tie
/// among them) are those of `scripts/perturbed-brute-force.py`. 3 of 4,000 + 8,000 Grid05
/// inputs and 2 of 24,000 more decoded as Grid05 were refused so.
#[test]
fn first_walk_gives_up_a_vertex_less_edge_met_far_out_that_a_ball_reaches_into() {
    let four = [
        Ball::new([-3.0, -3.5, -3.5], 1.0),
        Ball::new([-2.0, -3.0, -3.5], 2.0),
        Ball::new([-2.5, 0.5, -0.5], 1.5),
        Ball::new([-2.5, -0.5, 1.5], 1.5),
    ];
    let d = builds_valid(&four);
    assert!(d.vertices().is_empty());
    let ten = [
        Ball::new([-0.5, -4.0, -1.5], 0.5),
        Ball::new([2.0, -3.0, 3.5], 0.5),
        Ball::new([1.0, -3.0, 2.0], 1.0),
        Ball::new([-3.0, -3.5, -3.5], 1.0),
        Ball::new([2.0, -3.5, 1.5], 1.5),
        Ball::new([-2.0, -3.0, -3.5], 2.0),
        Ball::new([-2.5, 0.5, -0.5], 1.5),
        Ball::new([1.0, 1.0, -3.5], 1.0),
        Ball::new([-2.5, -0.5, 1.5], 1.5),
        Ball::new([1.5, 3.0, 0.0], 1.5),
    ];
    let d = builds_valid(&ten);
    let expected = [[0, 2, 4, 5], [0, 2, 4, 8], [0, 2, 5, 8], [0, 4, 5, 8], [1, 2, 4, 8], [1, 2, 4, 9], [1, 2, 8, 9], [2, 4, 5, 8], [2, 4, 8, 9], [4, 5, 6, 7], [4, 5, 6, 8], [4, 6, 7, 9], [4, 6, 8, 9]];
    assert_eq!(vertex_quads(&d), expected.to_vec());
}
