"""The packaged FMU through independent FMI tools: fmpy (XSD + semantic validation, CS
simulation with an input file, low-level calls), fmu-manipulation-toolbox (``fmutool -check``)
and libcosimpy (the OSP libcosim master, two instances coupled).

Setup: ``build/python-env`` (creates .venv with pinned versions), then
``.venv/bin/python -m pytest tests/python``. The FMU comes from the ``fmu`` fixture
(conftest.py).
"""

import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
MODEL_IDENTIFIER = "EncasedDifferentialGearbox"
OMEGA_3000 = 3000 * math.pi / 30


def test_fmpy_validate_finds_no_problems(fmu):
    from fmpy.validation import validate_fmu

    assert validate_fmu(str(fmu)) == []


def test_checked_in_design_card_is_xsd_valid():
    import fmpy
    from lxml import etree

    xsd = Path(fmpy.__file__).parent / "schema" / "fmi2" / "fmi2ModelDescription.xsd"
    schema = etree.XMLSchema(etree.parse(str(xsd)))
    doc = etree.parse(str(ROOT / "modelDescription.xml"))
    assert schema.validate(doc), schema.error_log


def test_fmutool_check_reports_no_error(fmu):
    fmutool = shutil.which("fmutool", path=str(Path(sys.executable).parent)) or "fmutool"
    done = subprocess.run(
        [fmutool, "-input", str(fmu), "-check"], capture_output=True, text=True
    )
    log = done.stdout + done.stderr
    # rc 7: errors found; rc 1: the checker crashed.
    assert done.returncode == 0, log
    assert "ERROR" not in log, log
    assert "No semantic error" in log, log


def test_fmpy_simulates_with_an_input_file(fmu, tmp_path):
    from fmpy import read_model_description, simulate_fmu
    from fmpy.util import read_csv

    md = read_model_description(str(fmu), validate=True)
    start = {v.name: float(v.start) for v in md.modelVariables if v.causality == "input"}
    t_d, t_l = start["input_torque"], start["load_torque"]
    csv = tmp_path / "input.csv"
    csv.write_text(
        "time,input_torque,load_torque\n"
        f"0,{t_d!r},{t_l!r}\n0.02,{t_d!r},{t_l!r}\n0.02,{1.1 * t_d!r},{t_l!r}\n0.05,{1.1 * t_d!r},{t_l!r}\n"
    )
    signals = read_csv(str(csv))
    outputs = ["input_speed", "output_speed", "output_torque", "mesh_force_differential_external_1",
               "mesh_force_rms_encased_internal_5", "dynamic_deviation_differential_external"]
    res = simulate_fmu(
        str(fmu),
        fmi_type="CoSimulation",
        stop_time=0.05,
        output_interval=1e-3,
        input=signals,
        output=outputs,
        validate=True,
    )
    assert len(res) == 51
    assert np.allclose(np.diff(res["time"]), 1e-3)
    for name in outputs:
        assert np.all(np.isfinite(res[name])), name
    # Prescribed speed: the rigid-body speed is held; the elastic part rides on it.
    assert np.allclose(res["input_speed"], OMEGA_3000, rtol=1e-3)
    # The reference ratio 1 + u1(1 + u2); the start load balances the input torque less the
    # gearbox's losses (2.3 % at rated).
    ratio = 1 + 2.6 * (1 + 106 / 44)
    assert 0.95 * ratio * t_d < t_l < 0.99 * ratio * t_d
    assert np.allclose(res["output_speed"], OMEGA_3000 / ratio, rtol=1e-2)
    assert abs(res["output_torque"][0] - t_l) < 1e-6 * t_l
    assert res["mesh_force_rms_encased_internal_5"][-1] > 0
    # Start values and display units: 200 rad/s initial speed.
    res2 = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=0.01, output_interval=1e-3,
                        start_values={"initial_speed": 200.0, "planet_bearing_model": 1},
                        output=["input_speed"])
    assert np.allclose(res2["input_speed"], 200.0, rtol=1e-3)


def test_fmpy_low_level_calls(fmu):
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    from fmpy.fmi1 import FMICallException

    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    d = extract(str(fmu))
    try:
        s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=MODEL_IDENTIFIER, instanceName="py")
        s.instantiate(loggingOn=True)
        with pytest.raises(FMICallException):
            s.terminate()  # illegal from instantiated
        with pytest.raises(FMICallException):
            s.setReal([vr["differential_eccentricity"]], [1.5])
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
        state = s.getFMUState()
        s.doStep(currentCommunicationPoint=1e-3, communicationStepSize=1e-3)
        a = s.getReal([vr["mesh_force_differential_external_1"], vr["output_torque"]])
        blob = s.serializeFMUState(state)
        restored = s.deserializeFMUState(blob)
        s.setFMUState(restored)
        s.doStep(currentCommunicationPoint=1e-3, communicationStepSize=1e-3)
        b = s.getReal([vr["mesh_force_differential_external_1"], vr["output_torque"]])
        assert a == b  # bit-identical continuation
        corrupted = bytearray(blob)
        corrupted[len(corrupted) // 2] ^= 0xFF
        with pytest.raises(FMICallException):
            s.deserializeFMUState(bytes(corrupted))
        s.freeFMUState(state)
        s.freeFMUState(restored)
        s.terminate()
        s.reset()
        s.enterInitializationMode()
        s.exitInitializationMode()
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
        s.terminate()
        s.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)


def test_libcosim_runs_two_coupled_instances(fmu):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_step_size(step_size=int(1e-3 * 1e9))  # ns
    a = ex.add_local_slave(CosimLocalSlave(fmu_path=str(fmu), instance_name="gear1"))
    b = ex.add_local_slave(CosimLocalSlave(fmu_path=str(fmu), instance_name="gear2"))
    v = {x.name.decode(): x.reference for x in ex.slave_variables(a)}
    # gear2's load is gear1's delivered torque.
    ex.connect_real_variables(a, v["output_torque"], b, v["load_torque"])
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=int(0.03e9))
    assert ex.status().current_time == int(0.03e9)
    speed_a, torque_a = obs.last_real_values(a, [v["input_speed"], v["output_torque"]])
    (load_b,) = obs.last_real_values(b, [v["load_torque"]])
    assert abs(speed_a - OMEGA_3000) < 1e-3 * OMEGA_3000
    assert math.isfinite(torque_a) and torque_a > 0
    assert math.isfinite(load_b) and load_b > 0


def test_the_shipped_binary_runs_on_old_glibc(fmu, tmp_path):
    """The .so needs no glibc symbol newer than EDGT_GLIBC_FLOOR (build/test sets 2.17 for the
    library build/fmu-binary makes); read with binutils' objdump -T."""
    import os
    import re
    import zipfile

    floor = os.environ.get("EDGT_GLIBC_FLOOR")
    if not floor:
        pytest.skip("EDGT_GLIBC_FLOOR is not set: the FMU under test is a host build")
    so = tmp_path / "lib.so"
    with zipfile.ZipFile(fmu) as z:
        so.write_bytes(z.read(f"binaries/linux64/{MODEL_IDENTIFIER}.so"))
    out = subprocess.run(["objdump", "-T", str(so)], capture_output=True, text=True, check=True)
    versions = {tuple(int(x) for x in v.split(".")) for v in re.findall(r"GLIBC_([0-9.]+)", out.stdout)}
    assert versions, out.stdout[:500]
    wanted = tuple(int(x) for x in floor.split("."))
    assert max(versions) <= wanted, f"needs GLIBC_{'.'.join(map(str, max(versions)))}"


def test_the_shipped_binary_names_no_build_machine_directory(fmu, tmp_path):
    """build/fmu-binary remaps the cargo home and the checkout (--remap-path-prefix): the shipped
    library carries no path of the machine that built it."""
    import os
    import zipfile

    if not os.environ.get("EDGT_GLIBC_FLOOR"):
        pytest.skip("EDGT_GLIBC_FLOOR is not set: the FMU under test is a host build")
    with zipfile.ZipFile(fmu) as z:
        data = z.read(f"binaries/linux64/{MODEL_IDENTIFIER}.so")
    cargo_home = os.environ.get("CARGO_HOME", os.path.expanduser("~/.cargo"))
    for directory in {str(ROOT), cargo_home, os.path.expanduser("~")}:
        assert directory.encode() + b"/" not in data, directory

