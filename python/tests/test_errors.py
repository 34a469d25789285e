"""Every error path raises flowcert.InputError (a ValueError) with the CLI's message."""

import numpy as np
import pytest

import flowcert


def raised(call, *args, **kwargs):
    with pytest.raises(flowcert.InputError) as info:
        call(*args, **kwargs)
    return str(info.value)


def test_input_error_is_a_value_error():
    assert issubclass(flowcert.InputError, ValueError)


def test_missing_file(cli, tmp_path):
    path = str(tmp_path / "missing.xyz")
    message = raised(flowcert.read_points, path)
    assert message == f"{path}: cannot open file"
    assert message == cli.error("critical", path)


def test_nan_in_a_file_and_in_an_array(cli, write_points):
    path = write_points([[0, 0], [1, "nan"], [0, 1]])
    message = raised(flowcert.read_points, path)
    assert message == cli.error("critical", path)
    assert message.startswith(f"{path}:2: ") and "nan" in message
    # an array's row r is "line r" of the same message
    array = np.array([[0.0, 0.0], [1.0, np.nan], [0.0, 1.0]])
    assert raised(flowcert.critical_points, array) == "array" + message[len(path):]


def test_empty_input(cli, write_points):
    path = write_points([])
    message = raised(flowcert.read_points, path)
    assert message == cli.error("critical", path) == f"{path}: no points in input"
    assert raised(flowcert.points, np.empty((0, 2))) == "array: no points in input"
    assert raised(flowcert.points, []) == "array: no points in input"


def test_duplicate_points(cli, write_points):
    path = write_points([[0, 0], [1, 0], [0, 0]])
    message = raised(flowcert.read_points, path)
    assert message == cli.error("critical", path)
    assert "duplicate point: repeats line 1" in message
    assert len(flowcert.read_points(path, dedupe=True)) == 2


def test_points_that_do_not_span_the_plane(cli, write_points):
    path = write_points([[0, 0], [1, 1], [2, 2]])
    message = raised(flowcert.critical_points, path)
    assert message == cli.error("critical", path)
    assert "span only a 1-dimensional affine subspace" in message


def test_wrong_array_shape():
    assert "expected an (n, 2) or (n, 3) array" in raised(flowcert.points, np.zeros((4, 5)))


def test_bad_flow_start(cli, write_points):
    path = write_points([[0, 0], [4, 0], [2, 3]])
    message = raised(flowcert.flow, path, [1, 2, 3])
    assert message == cli.error("flow", path, "--from", "1,2,3") == "--from needs 2 coordinates, got 3"
    assert raised(flowcert.flow, path, ["1", "x"]) == cli.error("flow", path, "--from", "1,x")


def test_bad_surface_spec(cli, write_points):
    path = write_points([[0, 0], [4, 0], [2, 3]])
    message = raised(flowcert.reconstruct, path, surface="blob:a=1")
    assert message == cli.error("reconstruct", path, "--surface", "blob:a=1")


def test_bad_mesh():
    message = raised(flowcert.homology, np.zeros((3, 3)), [[0, 1, 7]])
    assert "simplices[0]" in message
