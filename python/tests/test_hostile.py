"""What a hostile user tries: huge shapes, complex numbers, invalid generated inputs, Ctrl-C,
threads and misread arguments. Each raises a Python ``Exception`` (never aborts the
interpreter, never pyo3's ``PanicException``, which is not an ``Exception``), and the cases that
could abort or hang run in a child interpreter under a memory limit and a timeout."""

from __future__ import annotations

import subprocess
import sys
import textwrap

import numpy as np
import pytest

import kirchhoff as k
from kirchhoff import generated

# the child's address-space limit: an allocation numpy would refuse with MemoryError must be
# refused the same way, not abort the process
MEMORY_LIMIT = 6 << 30


def child(code: str, timeout: float = 120.0, limit: bool = True) -> str:
    """Runs `code` in a fresh interpreter, under MEMORY_LIMIT unless `limit` is false; returns
    its stdout, failing the test if it aborted, was killed, hung or exited non-zero."""
    prelude = textwrap.dedent(
        f"""
        import resource
        resource.setrlimit(resource.RLIMIT_AS, ({MEMORY_LIMIT}, {MEMORY_LIMIT}))
        """
    ) if limit else ""
    r = subprocess.run(
        [sys.executable, "-c", prelude + textwrap.dedent(code)],
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    assert r.returncode == 0, f"exit {r.returncode}\n{r.stdout}\n{r.stderr}"
    return r.stdout


@pytest.mark.parametrize("limit", [True, False], ids=["memory-limit", "no-limit"])
def test_huge_sizes_raise_memory_error(limit: bool) -> None:
    # without a limit too: the allocator reserves address space without committing it, so
    # the package compares a request with the machine's memory before making it
    out = child(
        """
        import kirchhoff as k
        cases = {
            "identity 1e12": lambda: k.SO3.identity((10**6, 10**6)),
            "identity 2**62": lambda: k.SO3.identity((2**62,)),
            "identity wraps": lambda: k.SO3.identity((2**32,) * 3),
            "broadcast": lambda: k.SO3.identity((100000, 1)) @ k.SO3.identity((100000,)),
            "BatchEnv": lambda: k.BatchEnv(10**10),
            "sweep": lambda: k.sweep({"samples": 10**12}),
        }
        for name, f in cases.items():
            try:
                f()
                print(name, "returned")
            except BaseException as e:
                print(name, type(e).__name__, isinstance(e, Exception))
        """,
        limit=limit,
    )
    for name in ["identity 1e12", "identity 2**62", "identity wraps", "broadcast", "BatchEnv", "sweep"]:
        assert f"{name} MemoryError True" in out, out


def test_a_run_too_long_is_refused_before_it_starts() -> None:
    config = {"integrator": {"horizon": 1e6, "step": 1e-6}}
    with pytest.raises(ValueError, match="steps, more than max_steps"):
        k.simulate(config)


def test_complex_input_is_refused() -> None:
    with pytest.raises(TypeError, match="complex"):
        k.SO3.exp(np.ones(3) * (1 + 1j))
    with pytest.raises(TypeError, match="complex"):
        k.SO3.exp([1j, 0, 0])
    storage = np.zeros(generated.pack("lyapunov", **_lyapunov_fields()).shape, dtype=complex)
    with pytest.raises(TypeError, match="complex"):
        generated.lyapunov(storage)
    env = k.BatchEnv(2)
    with pytest.raises(TypeError, match="complex"):
        env.step(np.zeros((2, 6), dtype=complex))


def _lyapunov_fields() -> dict[str, np.ndarray]:
    q = np.array([0.0, 0.0, 0.0, 1.0])
    v = np.array([0.1, -0.2, 0.3])
    return dict(
        q=q, x=v, pi=v, p=v, q_d=q, x_d=-v, pi_d=v, p_d=v,
        i_inv=np.eye(6) * 0.5, k_rp=np.array([1.0, 2.0, 3.0]), k_xp=np.eye(3) * 4.0,
    )


def test_generated_inputs_are_checked_against_what_their_fields_promise() -> None:
    f = _lyapunov_fields()
    ok = generated.lyapunov(**f)
    assert np.isfinite(ok)
    for name, value, rule in [
        ("q", np.zeros(4), "not a unit quaternion"),
        ("q", 3 * f["q"], "not a unit quaternion"),
        ("q_d", np.array([0.0, 0.0, 0.0, 1.1]), "not a unit quaternion"),
        ("i_inv", -np.eye(6), "not symmetric positive definite"),
        ("i_inv", np.eye(6) + np.triu(np.ones((6, 6)), 1), "not symmetric positive definite"),
        ("k_xp", -np.eye(3), "not symmetric positive definite"),
        ("k_rp", np.array([-1.0, -2.0, 1.0]), "not a rotation stiffness"),
    ]:
        with pytest.raises(ValueError, match=rule):
            generated.lyapunov(**{**f, name: value})
    # a batch names the element
    qs = np.tile(f["q"], (5, 1))
    qs[3] *= 2
    with pytest.raises(ValueError, match=r"q\[3\]"):
        generated.lyapunov(**{**f, "q": qs})
    # normalize=True divides by the norm first; a zero quaternion has no direction
    assert generated.lyapunov(**{**f, "q": 3 * f["q"]}, normalize=True) == ok
    with pytest.raises(ValueError, match="zero quaternion"):
        generated.lyapunov(**{**f, "q": np.zeros(4)}, normalize=True)
    # the packed storage is checked too
    storage = generated.pack("lyapunov", **{**f, "q": 3 * f["q"]})
    with pytest.raises(ValueError, match="not a unit quaternion"):
        generated.lyapunov(storage)
    assert generated.lyapunov(storage, normalize=True) == ok


def test_lanes_take_only_the_forms_that_exist() -> None:
    fields = generated.fields("control_law")
    assert fields
    for bad in [3, 5, 16]:
        with pytest.raises(ValueError, match="lanes forms of 2, 4 and 8"):
            generated.call("control_law", np.zeros((1, sum(int(np.prod(s)) for _, s, _, _ in fields))), lanes=bad)
    with pytest.raises(ValueError, match="has no lanes form"):
        generated.lyapunov(**_lyapunov_fields(), lanes=2)


def test_misread_arguments_are_refused() -> None:
    with pytest.raises(TypeError, match="expected a dict"):
        k.sweep([3, 9])  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="expected a dict"):
        k.sweep([])  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"config\['helix'\]\['radius'\] = nan"):
        k.simulate({"helix": {"radius": float("nan")}})
    with pytest.raises(TypeError):
        k.SO3.identity("3")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="negative"):
        k.SO3.identity(-1)
    assert k.SO3.identity(3).as_quat().shape == (3, 4)


def test_an_env_that_ended_without_autoreset_stops_and_says_so() -> None:
    env = k.BatchEnv(2, autoreset=False)
    env.reset(seed=1)
    before = env.state()
    # a wrench that sends the state to infinity in one step
    obs, reward, terminated, truncated = env.step(np.full((2, 6), 1e300))
    assert terminated.all() and np.all(np.isfinite(obs)) and np.all(np.isfinite(reward))
    t = env.time()
    assert np.all(t == 0.0), "time stops at the last finite state"
    state = env.state()
    assert np.all(np.isfinite(state.as_array())) and np.all(np.isfinite(env.tracker_wrench()))
    assert np.array_equal(state.as_array(), before.as_array())
    with pytest.raises(RuntimeError, match="autoreset is off: reset it first"):
        env.step(np.zeros((2, 6)))
    env.reset(mask=[True, True])
    env.step(np.zeros((2, 6)))
    assert np.all(env.time() > 0)


def test_a_batch_env_used_from_eight_threads_never_deadlocks() -> None:
    out = child(
        """
        import threading
        import numpy as np
        import kirchhoff as k
        env = k.BatchEnv(64)
        errors = []
        def work(i):
            try:
                for _ in range(40):
                    env.step(env.tracker_wrench())
                    env.state(); env.time()
                    if i % 2:
                        env.reset()
            except BaseException as e:
                errors.append(repr(e))
        threads = [threading.Thread(target=work, args=(i,)) for i in range(8)]
        for t in threads: t.start()
        for t in threads: t.join()
        print("done", errors)
        """,
        timeout=60,
    )
    assert "done []" in out, out


@pytest.mark.parametrize(
    ("setup", "call"),
    [
        # the body-frame law converges on the climbing helix, so the run lasts (about 5 s)
        ("", "k.simulate({'controller': {'frame': 'body'}, 'integrator': {'method': 'rkmk4', 'horizon': 1e4, 'step': 1e-3, 'output_every': 1000}})"),
        ("", "k.sweep({'samples': 100000, 'horizon': 30})"),
        # the array is made first (touching its pages takes a second here)
        ("u = np.ones((2 * 10**7, 3))", "k.SO3.exp(u)"),
    ],
)
def test_ctrl_c_stops_a_long_call_within_half_a_second(setup: str, call: str) -> None:
    # a fresh interpreter: the first call of a process is the one that once panicked
    out = child(
        f"""
        import os, signal, threading, time
        import numpy as np
        import kirchhoff as k
        {setup}
        sent = []
        def interrupt():
            sent.append(time.perf_counter())
            os.kill(os.getpid(), signal.SIGINT)
        threading.Timer(0.05, interrupt).start()
        try:
            {call}
            print("finished")
        except KeyboardInterrupt:
            print("interrupted after", time.perf_counter() - sent[0])
        """
    )
    assert "interrupted after" in out, out
    assert float(out.split("interrupted after")[1]) < 0.5, out


def test_no_rust_panic_reaches_python_at_any_boundary() -> None:
    """Every public function and method of the compiled module, called with hostile
    arguments, raises an ``Exception`` or returns: never a ``PanicException``, never an abort
    (under a memory limit, in a child)."""
    out = child(
        """
        import inspect, itertools
        import numpy as np
        import kirchhoff as k
        from kirchhoff import _kirchhoff as m
        HOSTILE = [None, -1, 0, 2**64, 1e308, float("nan"), "x", 1j, [], [[]], (2**40,),
                   np.zeros((0, 3)), np.zeros((2, 0)), np.full((3,), np.inf),
                   np.ones(3, dtype=complex), np.array(["a"]), object()]
        targets = []
        for name, obj in vars(m).items():
            if name.startswith("_"):
                continue
            if inspect.isclass(obj):
                for meth, f in vars(obj).items():
                    if not meth.startswith("_") and callable(getattr(obj, meth, None)):
                        targets.append((f"{name}.{meth}", getattr(obj, meth)))
                # and the methods of an instance, where one can be made
                try:
                    inst = obj.identity((2,)) if hasattr(obj, "identity") else None
                except Exception:
                    inst = None
                if obj is m.BatchEnv:
                    inst = m.BatchEnv(2)
                if inst is not None:
                    for meth in dir(inst):
                        f = getattr(inst, meth, None)
                        if not meth.startswith("_") and callable(f):
                            targets.append((f"{name}().{meth}", f))
            elif callable(obj):
                targets.append((name, obj))
        bad = []
        calls = 0
        for name, f in targets:
            for n in range(0, 3):
                for args in itertools.product(HOSTILE, repeat=n) if n < 2 else [(a, a) for a in HOSTILE]:
                    calls += 1
                    try:
                        f(*args)
                    except Exception:
                        pass
                    except BaseException as e:
                        bad.append((name, args, type(e).__name__, str(e)[:200]))
        print("calls", calls, "targets", len(targets))
        print("bad", bad)
        """,
        timeout=600,
    )
    assert "bad []" in out, out
    assert int(out.split("targets ")[1].split()[0]) > 20, out


def test_an_initial_state_that_overflows_is_a_value_error() -> None:
    with pytest.raises(ValueError, match="the initial state at t = 0 s is not finite in f64"):
        k.simulate({"helix": {"radius": 1e150}})
    with pytest.raises(ValueError, match="the desired trajectory at t = 0 s is not finite"):
        k.simulate({"helix": {"radius": 1e308}})


def test_a_sweep_dict_may_give_a_table_in_part() -> None:
    rows = k.sweep({"samples": 2, "horizon": 1.0, "base": {"ideal": {"helix": {"radius": 3.0}}}})
    assert len(rows["index"]) == 2


def test_a_run_manifest_carries_its_certificate() -> None:
    run = k.simulate({"integrator": {"horizon": 0.1}})
    cert = run.manifest["certificate"]
    assert cert["level"] > 0 and cert["initial"] > 0 and cert["hypotheses"] in (
        "hold", "unbounded_lever_arm", "outside_theorem")


@pytest.mark.parametrize("group", ["SO3", "SE3", "SE2"])
def test_an_inverse_jacobian_that_does_not_exist_is_refused(group: str) -> None:
    cls = getattr(k, group)
    n = cls.DOF
    for turns in (1, 2):
        u = np.zeros(n)
        u[0] = 2 * np.pi * turns  # the rotation's first coordinate (rotation first)
        for name in ("left_jacobian_inverse", "right_jacobian_inverse"):
            with pytest.raises(ValueError, match=rf"tangent: .*within rounding of {turns} whole turn"):
                getattr(cls, name)(u)
        # a batch names the element; the Jacobian itself exists there
        batch = np.zeros((3, n))
        batch[2, 0] = 2 * np.pi * turns
        with pytest.raises(ValueError, match=r"tangent\[2\]"):
            cls.left_jacobian_inverse(batch)
        assert np.all(np.isfinite(cls.left_jacobian(u)))
    # away from a whole turn the inverse is given, and inverts J
    u = np.zeros(n)
    u[0] = 2 * np.pi - 1e-6
    j, ji = cls.left_jacobian(u), cls.left_jacobian_inverse(u)
    assert np.allclose(j @ ji, np.eye(n), atol=1e-8)
