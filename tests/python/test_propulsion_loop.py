"""The FMU in the loop a propulsion engineer puts it in: fmpy's FMU2Slave between a governed
engine and a propeller, explicit (Jacobi) coupling, the recommended connections (torques in,
step-mean speeds back), realistic shaft-line inertias set on the FMU (20 kg·m² at the engine,
5 000 kg·m² propeller and entrained water), free speed mode.

* Engine: PI speed governor on ``input_speed_mean`` with anti-windup (conditional integration)
  and a torque limit.
* Propeller: Q = k·ω·|ω| on ``output_speed_mean``, k chosen so that rated torque balances at
  3000 r/min input.
* Load step: k → 1.3·k (+30 % propeller load) at 4 s.

Checks: stable at communication steps 1e-2, 1e-3 and 1e-4 s (bounded speeds and mesh forces,
every DoStep fmi2OK), the settled speed equal between the three within 0.2 %, and a run-up from
rest under the governor.
"""

import math

import numpy as np
import pytest

W_RATED = 3000 * math.pi / 30          # input speed set point [rad/s]
T_RATED = 1.0e6 / W_RATED              # rated input torque [N·m]
J_ENGINE, J_PROPELLER = 20.0, 5000.0   # attached inertias [kg·m²]
T_LIMIT = 1.5 * T_RATED                # governor torque limit [N·m]


class Loop:
    """One FMU instance with its engine and propeller."""

    def __init__(self, fmu, name, initial_speed):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        md = read_model_description(str(fmu))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.dir = extract(str(fmu))
        self.s = FMU2Slave(guid=md.guid, unzipDirectory=self.dir,
                           modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.s.instantiate()
        v = self.vr
        self.s.setInteger([v["speed_mode"]], [1])
        self.s.setReal([v["input_inertia"], v["output_inertia"], v["initial_speed"]],
                       [J_ENGINE, J_PROPELLER, initial_speed])
        self.s.setupExperiment(startTime=0.0)
        self.s.enterInitializationMode()
        self.ratio, train = self.s.getReal([v["ratio"], v["train_inertia_input"]])
        self.k = self.ratio * T_RATED / (W_RATED / self.ratio) ** 2
        # Consistent initial conditions: the torques are set before the initialization ends.
        w_out = initial_speed / self.ratio
        self.integral = T_RATED if initial_speed > 0 else 0.0
        self.s.setReal([v["input_torque"], v["load_torque"]],
                       [self.integral, self.k * w_out * abs(w_out)])
        self.s.exitInitializationMode()
        # Governor tuned on the shaft line referred to the input: J = J_in + J_out/i² + the
        # train's own inertia, propeller damping dQ/dω = 2kω/i² at rated speed.
        j = J_ENGINE + J_PROPELLER / self.ratio ** 2 + train
        c = 2 * self.k * (W_RATED / self.ratio) / self.ratio ** 2
        wn, zeta = 2.0, 0.8
        self.ki, self.kp = j * wn ** 2, 2 * zeta * wn * j - c

    def run(self, h, t_end, t_step=None):
        v, s = self.vr, self.s
        out = []
        t = 0.0
        w_in, w_out = s.getReal([v["input_speed_mean"], v["output_speed_mean"]])
        for _ in range(int(round(t_end / h))):
            k = self.k * (1.3 if t_step is not None and t >= t_step else 1.0)
            error = W_RATED - w_in
            demand = self.kp * error + self.integral
            torque = min(max(demand, 0.0), T_LIMIT)
            if torque == demand:   # anti-windup: integrate only when not limited
                self.integral += self.ki * error * h
            load = k * w_out * abs(w_out)
            s.setReal([v["input_torque"], v["load_torque"]], [torque, load])
            s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
            w_in, w_out, f_max, f_min = s.getReal([
                v["input_speed_mean"], v["output_speed_mean"],
                v["mesh_force_max_differential_external_1"],
                v["mesh_force_min_differential_external_1"]])
            out.append((t, w_in, w_out, torque, load, f_max, f_min))
        return np.array(out)

    def close(self):
        import shutil

        self.s.terminate()
        self.s.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


@pytest.fixture(scope="module")
def load_steps(fmu):
    runs = {}
    for h in (1e-2, 1e-3, 1e-4):
        loop = Loop(fmu, f"loop{h}", W_RATED)
        runs[h] = loop.run(h, t_end=12.0, t_step=4.0)
        loop.close()
    return runs


@pytest.mark.parametrize("h", [1e-2, 1e-3, 1e-4])
def test_a_load_step_stays_stable(load_steps, h):
    a = load_steps[h]
    assert np.all(np.isfinite(a))
    after = a[a[:, 0] > 4.0]
    # The governor holds the speed: a dip of a few per cent, no growing oscillation.
    assert after[:, 1].min() > 0.95 * W_RATED and after[:, 1].max() < 1.01 * W_RATED
    last = a[a[:, 0] > 10.0]
    assert np.ptp(last[:, 1]) < 1e-3 * W_RATED
    # Mesh forces stay near the static force of the loaded train (14.8 kN at rated torque,
    # ×1.3 after the step; the mesh-frequency vibration adds about ±45 %).
    static = 1.3 * T_RATED / (3 * 0.0716725)
    assert after[:, 5].max() < 2.0 * static and after[:, 6].min() > 0.0


def test_the_settled_speed_does_not_depend_on_the_step(load_steps):
    settled = {h: a[a[:, 0] > 11.0][:, 1].mean() for h, a in load_steps.items()}
    for h, w in settled.items():
        assert abs(w / settled[1e-4] - 1) < 2e-3, settled
        assert abs(w / W_RATED - 1) < 2e-3, settled
    # Ratio of the step-mean speeds: the kinematic ratio once settled.
    a = load_steps[1e-3]
    end = a[a[:, 0] > 11.0]
    ratio = (end[:, 1] / end[:, 2]).mean()
    assert abs(ratio / (1 + 2.6 * (1 + 106 / 44)) - 1) < 1e-4


def test_a_run_up_from_rest_under_the_governor(fmu):
    loop = Loop(fmu, "runup", 0.0)
    a = loop.run(1e-3, t_end=12.0)
    loop.close()
    assert np.all(np.isfinite(a))
    assert a[0, 1] < 0.01 * W_RATED
    assert abs(a[-1, 1] / W_RATED - 1) < 2e-3
    # The engine ran at its torque limit on the way up and the speed rose monotonically there
    # (in 50 ms means: the torque step at the start rings the engine's torsional mode).
    limited = a[a[:, 3] == T_LIMIT]
    assert len(limited) > 1000
    means = limited[: len(limited) // 50 * 50, 1].reshape(-1, 50).mean(axis=1)
    assert np.all(np.diff(means) > 0)
