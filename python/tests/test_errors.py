"""evd_status values become exceptions carrying evd_last_error(); Python-side argument checks."""

import threading

import numpy as np
import pytest

import evd

GOOD = [[0, 0, 0, 1.0], [4, 0, 0, 1.2], [0, 4, 0, 0.8], [0, 0, 4, 1.0], [3, 3, 3, 1.1]]


def with_ball(i, value, column):
    a = np.array(GOOD, dtype=float)
    a[i, column] = value
    return a


@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("column", [0, 2, 3])
def test_non_finite(value, column):
    with pytest.raises(evd.NonFiniteError) as info:
        evd.build(with_ball(3, value, column))
    err = info.value
    assert err.status == 2
    assert "ball 3" in str(err) and err.message == str(err)
    assert isinstance(err, evd.InvalidInputError) and isinstance(err, ValueError)
    assert isinstance(err, evd.EvdError)


def test_negative_radius():
    with pytest.raises(evd.NegativeRadiusError) as info:
        evd.build(with_ball(2, -0.5, 3))
    assert info.value.status == 3
    assert "ball 2" in str(info.value)
    assert not isinstance(info.value, evd.NonFiniteError)


def test_zero_radius_is_allowed():
    with evd.build(with_ball(2, 0.0, 3)) as d:
        assert d.counts.balls == 5


@pytest.mark.parametrize("grid_cell", [-1.0, np.nan, np.inf])
def test_invalid_options(grid_cell):
    with pytest.raises(evd.InvalidOptionsError) as info:
        evd.build(GOOD, grid_cell=grid_cell)
    assert info.value.status == 7
    assert "grid_cell" in str(info.value)


def test_explicit_grid_cell_gives_same_diagram():
    with evd.build(GOOD) as a, evd.build(GOOD, grid_cell=2.5) as b:
        np.testing.assert_array_equal(a.vertices.balls, b.vertices.balls)
        np.testing.assert_allclose(a.vertices.center, b.vertices.center)


@pytest.mark.parametrize(
    "bad",
    [
        np.zeros((5, 3)),
        np.zeros((5, 5)),
        np.zeros(4),
        np.zeros((2, 5, 4)),
        [[0, 0, 0, 1], [1, 1, 1]],  # ragged
    ],
)
def test_wrong_shape(bad):
    with pytest.raises(ValueError) as info:
        evd.build(bad)
    assert not isinstance(info.value, evd.EvdError)


def test_not_numbers():
    with pytest.raises((ValueError, TypeError)):
        evd.build([["a", "b", "c", "d"]])


def test_empty_input():
    with evd.build(np.empty((0, 4))) as d:
        assert d.counts == evd.Counts(0, 0, 0, 0, 0, 0)
        assert len(d.vertices) == 0 and d.vertices.balls.shape == (0, 4)
        assert d.vertices.center.shape == (0, 3)
        assert len(d.edges) == 0 and len(d.faces) == 0 and len(d.ball_info) == 0


def test_other_dtypes_and_layouts_are_converted():
    a = np.array(GOOD, dtype=float)
    ref = evd.build(a)
    f32 = evd.build(a.astype(np.float32))
    fortran = evd.build(np.asfortranarray(a))
    wide = np.hstack([a, np.zeros_like(a)])
    assert not wide[:, :4].flags.c_contiguous
    strided = evd.build(wide[:, :4])  # a non-contiguous view
    for d in (fortran, strided):
        np.testing.assert_array_equal(d.vertices.balls, ref.vertices.balls)
        np.testing.assert_array_equal(d.vertices.center, ref.vertices.center)
    assert len(f32.vertices) == len(ref.vertices)
    ints = evd.build([[0, 0, 0, 1], [4, 0, 0, 1], [0, 4, 0, 1], [0, 0, 4, 1], [3, 3, 3, 2]])
    assert ints.counts.balls == 5
    for d in (ref, f32, fortran, strided, ints):
        d.close()


def test_hierarchy():
    for cls in (evd.NonFiniteError, evd.NegativeRadiusError, evd.InvalidOptionsError):
        assert issubclass(cls, evd.InvalidInputError) and issubclass(cls, ValueError)
    for cls in (evd.TooLargeError, evd.DegenerateError, evd.InternalError, evd.NullPointerError):
        assert issubclass(cls, evd.EvdError) and not issubclass(cls, ValueError)
    statuses = {c.status for c in (evd.NullPointerError, evd.NonFiniteError, evd.NegativeRadiusError,
                                   evd.TooLargeError, evd.DegenerateError, evd.InternalError,
                                   evd.InvalidOptionsError)}
    assert statuses == set(range(1, 8))


def test_status_mapping_of_unknown_and_each_status():
    from evd.errors import check

    check(0)
    with pytest.raises(evd.DegenerateError):
        check(5)
    with pytest.raises(evd.TooLargeError):
        check(4)
    with pytest.raises(evd.EvdError) as info:
        check(99)
    assert type(info.value) is evd.EvdError and info.value.status == 99


def test_last_error_is_per_thread():
    """Each thread's exception carries the message of its own failure."""
    results = {}

    def run(name, balls):
        try:
            evd.build(balls)
        except evd.EvdError as e:
            results[name] = (type(e), str(e))

    threads = [
        threading.Thread(target=run, args=("nan", with_ball(1, np.nan, 0))),
        threading.Thread(target=run, args=("neg", with_ball(4, -1.0, 3))),
    ]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results["nan"][0] is evd.NonFiniteError and "ball 1" in results["nan"][1]
    assert results["neg"][0] is evd.NegativeRadiusError and "ball 4" in results["neg"][1]
