"""The Python module against the CLI: shapes and dtypes, equal results, errors, overhead.

Run by ctest from the repository root with PYTHONPATH=build/python and SKINPOSE_CLI set.
The bodies are the bundled examples (examples/bodies/), so nothing here needs MakeHuman's data.
"""
import os
import statistics
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import skinpose

CLI = os.environ.get("SKINPOSE_CLI", "build/apps/skinpose/skinpose")
EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "bodies"


def cli(*arguments):
    subprocess.run([CLI, "--threads", "2", *map(str, arguments)], check=True, capture_output=True)


def example(name):
    return skinpose.load_mesh(str(EXAMPLES / f"{name}.ply"))


def centred(vertices):
    """Bounding-box centred, as docs/design.md §6's metrics compare meshes."""
    return vertices - 0.5 * (vertices.max(axis=0) + vertices.min(axis=0))


def box_mesh():
    """A closed box: 8 vertices, 12 triangles, counter-clockwise from outside."""
    vertices = np.array([[x, y, z] for x in (0, 1) for y in (0, 2) for z in (0, 0.5)], dtype=np.float64)
    faces = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                      [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]], dtype=np.int64)
    return vertices, faces


@pytest.fixture(scope="module")
def model():
    return skinpose.Model()


@pytest.fixture(scope="module")
def pair():
    """A bundled body and another bundled body in a pose of the native protocol (4002 vertices each)."""
    return example("body_1"), example("pose_1")


def surface_gap(vertices, reference):
    """Mean distance from each vertex to the nearest reference vertex, both bounding-box centred:
    how far a body is from the reference's pose when no ground truth exists (another body)."""
    a, b = centred(vertices), centred(reference)
    return np.sqrt(((a[:, None, :] - b[None, :, :]) ** 2).sum(axis=2).min(axis=1)).mean()


def sphere_mesh(rings=10, segments=16):
    """A closed UV sphere of radius 0.3 m: enough vertices for the networks, no data needed."""
    vertices = [[0, 0.3, 0]]
    for i in range(1, rings):
        theta = np.pi * i / rings
        vertices += [[0.3 * np.sin(theta) * np.cos(2 * np.pi * j / segments), 0.3 * np.cos(theta),
                      0.3 * np.sin(theta) * np.sin(2 * np.pi * j / segments)] for j in range(segments)]
    vertices.append([0, -0.3, 0])
    ring = lambda i, j: 1 + (i - 1) * segments + j % segments
    last = len(vertices) - 1
    faces = [[0, ring(1, j + 1), ring(1, j)] for j in range(segments)]
    for i in range(1, rings - 1):
        for j in range(segments):
            faces += [[ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)], [ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)]]
    faces += [[last, ring(rings - 1, j), ring(rings - 1, j + 1)] for j in range(segments)]
    return np.array(vertices, dtype=np.float64), np.array(faces, dtype=np.int64)


def test_version_is_the_clis_and_the_model_is_the_shipped_one():
    lines = subprocess.run([CLI, "--version"], check=True, capture_output=True, text=True).stdout.splitlines()
    assert lines[0] == f"skinpose {skinpose.__version__}"
    # From the build tree both use the source tree's model (an installed module's: tests/install/).
    assert lines[1] == f"model: {skinpose.shipped_model_path()}"


def test_meshes_save_and_load_with_their_dtypes(tmp_path):
    vertices, faces = box_mesh()
    for name in ("box.obj", "box.ply", "box.glb"):
        skinpose.save_mesh(str(tmp_path / name), vertices, faces)
        mesh = skinpose.load_mesh(str(tmp_path / name))
        assert mesh.vertices.dtype == np.float32 and mesh.vertices.shape == (8, 3)
        assert mesh.faces.dtype == np.int32 and mesh.faces.shape == (12, 3)
        np.testing.assert_allclose(mesh.vertices, vertices, atol=1e-6)
        np.testing.assert_array_equal(mesh.faces, faces)


def test_rig_has_the_skeleton_and_weights_that_sum_to_one(model, pair):
    source, _ = pair
    rig = model.rig(source.vertices, source.faces)
    assert rig.joints.shape == (24, 3) and rig.joints.dtype == np.float32
    assert rig.weights.shape == (source.vertices.shape[0], 24) and rig.weights.dtype == np.float32
    np.testing.assert_allclose(rig.weights.sum(axis=1), 1.0, atol=1e-5)
    assert ((rig.weights > 0).sum(axis=1) <= 4).all()
    assert len(rig.parents) == 24 and rig.parents[0] == -1 and all(p < j for j, p in enumerate(rig.parents))
    assert rig.joint_names[0] == "pelvis" and len(set(rig.joint_names)) == 24
    # The head joint sits above the pelvis, within the body's bounds.
    head = rig.joint_names.index("head")
    assert rig.joints[head, 1] > rig.joints[0, 1] + 0.3
    # float64 / int64 input gives the same rig as float32 / int32.
    again = skinpose.rig(source.vertices.astype(np.float64), source.faces.astype(np.int64))
    np.testing.assert_allclose(again.joints, rig.joints, atol=1e-6)


def test_transfer_equals_the_cli(model, pair, tmp_path):
    source, reference = pair
    out = tmp_path / "cli.ply"
    cli("transfer", "--source", EXAMPLES / "body_1.ply", "--reference", EXAMPLES / "pose_1.ply", "-o", out)
    expected = skinpose.load_mesh(str(out)).vertices
    posed = model.transfer(source.vertices, source.faces, reference.vertices, reference.faces)
    assert posed.shape == source.vertices.shape and posed.dtype == np.float32
    assert model.last_reading.startswith(("reading: source", "note: no reading"))  # what the CLI prints of how it read them
    np.testing.assert_allclose(posed, expected, atol=1e-5)
    # And it is a transfer: far nearer the reference's surface than the unchanged source
    # (measured: 22 mm against 247 mm).
    assert surface_gap(posed, reference.vertices) < 0.3 * surface_gap(source.vertices, reference.vertices)
    # Options reach the library: read as Z-up meshes, the bodies lie down and the result differs.
    sideways = model.transfer(source.vertices, source.faces, reference.vertices, reference.faces, up="z")
    assert np.abs(sideways - posed).max() > 0.01


def test_a_meshs_own_skeleton_rigs_it(model, pair):
    source, reference = pair
    # A skeleton with our own names, as the rigging network gives it: the file's skeleton,
    # not the network, then rigs the source, and the result says so.
    rig = model.rig(source.vertices, source.faces)
    skeleton = {"names": rig.joint_names, "parents": rig.parents, "heads": rig.joints, "weights": rig.weights}
    posed = model.transfer(source.vertices, source.faces, reference.vertices, reference.faces, source_skeleton=skeleton)
    assert model.last_reading.startswith("reading: source rigged by its own skeleton"), model.last_reading
    assert surface_gap(posed, reference.vertices) < 0.3 * surface_gap(source.vertices, reference.vertices)
    model.transfer(source.vertices, source.faces, reference.vertices, reference.faces, source_skeleton=skeleton, file_skeletons=False)
    assert "own skeleton" not in model.last_reading
    with pytest.raises(ValueError, match=r"source_skeleton: weights must be \["):
        model.transfer(source.vertices, source.faces, reference.vertices, reference.faces, source_skeleton=dict(skeleton, weights=rig.weights[:10]))
    with pytest.raises(ValueError, match="source_skeleton: no 'heads'"):
        model.transfer(source.vertices, source.faces, reference.vertices, reference.faces, source_skeleton={"names": [], "parents": [], "weights": []})


def test_sequence_gives_one_posed_source_per_frame(model, pair):
    source, reference = pair
    frames = model.transfer_sequence(source.vertices, source.faces, [(reference.vertices, reference.faces), source.vertices],
                                     smoothing=0)
    assert frames.shape == (2,) + source.vertices.shape and frames.dtype == np.float32
    single = model.transfer(source.vertices, source.faces, reference.vertices, reference.faces)
    assert np.abs(frames[0] - single).mean() < 0.005  # batched networks, same pose
    # The mend of torn skin is on unless asked off, as in the CLI.
    assert np.array_equal(model.transfer(source.vertices, source.faces, reference.vertices, reference.faces, repair_tears=True), single)
    raw = model.transfer(source.vertices, source.faces, reference.vertices, reference.faces, repair_tears=False)
    assert raw.shape == single.shape and np.isfinite(raw).all()
    assert np.abs(frames[1] - source.vertices).mean() < np.abs(frames[0] - source.vertices).mean()


def test_animate_sequence_keys_the_rig_and_saves_an_animated_glb(model, pair, tmp_path):
    source, reference = pair
    frames = [(reference.vertices, reference.faces), source.vertices]
    animation = model.animate_sequence(source.vertices, source.faces, frames, smoothing=0, fps=24)
    assert animation.rotations.shape == (2, 24, 4) and animation.root_translations.shape == (2, 3)
    assert np.allclose(np.linalg.norm(animation.rotations, axis=2), 1, atol=1e-5)
    assert animation.times == [0, 1 / 24]
    assert np.array_equal(animation.frames, model.transfer_sequence(source.vertices, source.faces, frames, smoothing=0))
    assert 0 <= animation.rms_error_mm_per_m <= animation.max_error_mm_per_m
    assert animation.rig.joints.shape == (24, 3)
    animation.save(str(tmp_path / "motion.glb"))
    bound = skinpose.load_mesh(str(tmp_path / "motion.glb"))
    assert np.allclose(bound.vertices, source.vertices, atol=1e-6)  # bound at rest
    with pytest.raises(OSError, match="motion.obj: an animation is written as .glb or .gltf"):
        animation.save(str(tmp_path / "motion.obj"))


def test_bad_input_raises_the_cli_message(model, tmp_path):
    with pytest.raises(OSError, match="missing.obj: no such file"):
        skinpose.load_mesh(str(tmp_path / "missing.obj"))
    vertices, faces = box_mesh()
    with pytest.raises(ValueError, match=r"expected an array of shape \[N,3\]"):
        model.rig(vertices[:, :2], faces)
    broken = vertices.copy()
    broken[3, 1] = np.nan
    with pytest.raises(ValueError, match="mesh"):
        model.rig(broken, faces)
    with pytest.raises(ValueError):
        model.rig(vertices, faces + 100)
    with pytest.raises(ValueError, match="unknown option 'sideways'"):
        model.transfer(vertices, faces, vertices, faces, sideways=True)
    (tmp_path / "bad.pt").write_bytes(b"not a model")
    with pytest.raises(ValueError, match="bad.pt: not a skinpose model file"):
        skinpose.Model(str(tmp_path / "bad.pt"))
    sphere, sphere_faces = sphere_mesh()
    rig = model.rig(sphere, sphere_faces)
    with pytest.raises(ValueError, match="rig is written into .glb or .gltf only"):
        skinpose.save_mesh(str(tmp_path / "x.obj"), sphere, sphere_faces, rig)
    skinpose.save_mesh(str(tmp_path / "x.glb"), sphere, sphere_faces, rig)
    assert skinpose.load_mesh(str(tmp_path / "x.glb")).vertices.shape == sphere.shape


def test_the_gil_is_released_while_the_networks_run(model, pair):
    source, reference = pair
    worker = threading.Thread(target=model.transfer, args=(source.vertices, source.faces, reference.vertices, reference.faces))
    ticks = 0
    worker.start()
    while worker.is_alive():
        ticks += 1
        time.sleep(0.001)
    assert ticks > 20  # a held GIL would leave this thread waiting for the whole call


def test_python_costs_at_most_ten_percent_over_cpp_at_full_resolution(model):
    source, reference = example("body_full"), example("pose_1")
    assert source.vertices.shape[0] == 13380
    arguments = (source.vertices, source.faces, reference.vertices, reference.faces)
    model.transfer(*arguments)  # warm-up
    python, cpp = [], []
    for _ in range(3):
        started = time.perf_counter()
        model.transfer(*arguments)
        python.append(time.perf_counter() - started)
        cpp.append(model._last_transfer_seconds)  # the C++ part of the same call: load hits both alike
    ratio = statistics.median(python) / statistics.median(cpp)
    print(f"13380 vertices: Python {statistics.median(python) * 1e3:.1f} ms, C++ {statistics.median(cpp) * 1e3:.1f} ms, ratio {ratio:.3f}")
    assert ratio <= 1.10
