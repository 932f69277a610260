# The compiled module's types. Every group type is one element or a batch over leading axes;
# arrays are float64 unless said otherwise, shaped (..., *trailing).
from typing import Any, ClassVar, Literal, TypedDict, final, overload

from typing_extensions import Self

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
F64 = npt.NDArray[np.float64]
Bools = npt.NDArray[np.bool_]

__version__: str
GENERATED_FUNCTIONS: list[str]

# --- the configuration dicts, rendered from the Rust schema by `python -m kirchhoff._configs` ---
class Bluerov2HelixConfigController(TypedDict, total=False):
    frame: str
    restoring: str

class Bluerov2HelixConfigGains(TypedDict, total=False):
    k_rd: list[list[float]]
    k_rp: list[list[float]]
    k_xd: list[list[float]]
    k_xp: list[list[float]]

class Bluerov2HelixConfigHelix(TypedDict, total=False):
    climb_rate: float
    heading_offset: float
    radius: float
    rate: float

class Bluerov2HelixConfigIntegrator(TypedDict, total=False):
    atol: float
    divergence_floor: float
    divergence_growth: float
    horizon: float
    method: str
    output_every: int
    rtol: float
    step: float

class Bluerov2HelixConfigModelTermsRestoring(TypedDict, total=False):
    buoyancy: float
    centre_of_buoyancy: list[float]
    centre_of_gravity: list[float]
    weight: float

class Bluerov2HelixConfigModelTerms(TypedDict, total=False):
    current: list[float]
    disturbance_force: list[float]
    disturbance_torque: list[float]
    linear_damping: list[float]
    quadratic_damping: list[float]
    restoring: Bluerov2HelixConfigModelTermsRestoring

class Bluerov2HelixConfigPerturbation(TypedDict, total=False):
    momentum: list[float]
    position: list[float]
    rotation: list[float]

class Bluerov2HelixConfigVehicle(TypedDict, total=False):
    d: list[list[float]]
    j: list[list[float]]
    m: list[list[float]]

class Bluerov2HelixConfig(TypedDict, total=False):
    controller: Bluerov2HelixConfigController
    gains: Bluerov2HelixConfigGains
    helix: Bluerov2HelixConfigHelix
    integrator: Bluerov2HelixConfigIntegrator
    model_terms: Bluerov2HelixConfigModelTerms
    perturbation: Bluerov2HelixConfigPerturbation
    scenario: Literal["bluerov2-helix"]
    vehicle: Bluerov2HelixConfigVehicle

class Cybership2FigureEightConfigFigureEight(TypedDict, total=False):
    half_length: float
    half_width: float
    rate: float

class Cybership2FigureEightConfigGains(TypedDict, total=False):
    k_rd: float
    k_rp: float
    k_xd: list[list[float]]
    k_xp: list[list[float]]

class Cybership2FigureEightConfigIntegrator(TypedDict, total=False):
    atol: float
    divergence_floor: float
    divergence_growth: float
    horizon: float
    method: str
    output_every: int
    rtol: float
    step: float

class Cybership2FigureEightConfigModelTerms(TypedDict, total=False):
    current: list[float]
    disturbance_force: list[float]
    disturbance_torque: float
    linear_damping: list[list[float]]
    quadratic_damping: list[float]

class Cybership2FigureEightConfigPerturbation(TypedDict, total=False):
    heading: float
    momentum: list[float]
    position: list[float]

class Cybership2FigureEightConfigVessel(TypedDict, total=False):
    matrix: list[list[float]]

class Cybership2FigureEightConfig(TypedDict, total=False):
    figure_eight: Cybership2FigureEightConfigFigureEight
    gains: Cybership2FigureEightConfigGains
    integrator: Cybership2FigureEightConfigIntegrator
    model_terms: Cybership2FigureEightConfigModelTerms
    perturbation: Cybership2FigureEightConfigPerturbation
    scenario: Literal["cybership2-figure-eight"]
    vessel: Cybership2FigureEightConfigVessel

class Bluerov2RealisticConfigAllocation(TypedDict, total=False):
    force_weight: float
    method: str
    torque_weight: float

class Bluerov2RealisticConfigController(TypedDict, total=False):
    frame: str
    restoring: str

class Bluerov2RealisticConfigGains(TypedDict, total=False):
    k_rd: list[list[float]]
    k_rp: list[list[float]]
    k_xd: list[list[float]]
    k_xp: list[list[float]]

class Bluerov2RealisticConfigHelix(TypedDict, total=False):
    climb_rate: float
    heading_offset: float
    radius: float
    rate: float

class Bluerov2RealisticConfigIntegrator(TypedDict, total=False):
    atol: float
    divergence_floor: float
    divergence_growth: float
    horizon: float
    method: str
    output_every: int
    rtol: float
    step: float

class Bluerov2RealisticConfigModelTermsRestoring(TypedDict, total=False):
    buoyancy: float
    centre_of_buoyancy: list[float]
    centre_of_gravity: list[float]
    weight: float

class Bluerov2RealisticConfigModelTerms(TypedDict, total=False):
    current: list[float]
    disturbance_force: list[float]
    disturbance_torque: list[float]
    linear_damping: list[float]
    quadratic_damping: list[float]
    restoring: Bluerov2RealisticConfigModelTermsRestoring

class Bluerov2RealisticConfigPerturbation(TypedDict, total=False):
    momentum: list[float]
    position: list[float]
    rotation: list[float]

class Bluerov2RealisticConfigSamplingNoise(TypedDict, total=False):
    attitude: float
    momentum: float
    position: float

class Bluerov2RealisticConfigSampling(TypedDict, total=False):
    delay: int
    noise: Bluerov2RealisticConfigSamplingNoise
    observer_gain: float
    rate: float
    reanchor: bool
    seed: int

class Bluerov2RealisticConfigThrusters(TypedDict, total=False):
    deadband: float
    layout: list[Any]
    max_forward: float
    max_reverse: float
    time_constant: float

class Bluerov2RealisticConfigVehicle(TypedDict, total=False):
    d: list[list[float]]
    j: list[list[float]]
    m: list[list[float]]

class Bluerov2RealisticConfig(TypedDict, total=False):
    allocation: Bluerov2RealisticConfigAllocation
    controller: Bluerov2RealisticConfigController
    gains: Bluerov2RealisticConfigGains
    helix: Bluerov2RealisticConfigHelix
    integrator: Bluerov2RealisticConfigIntegrator
    model_terms: Bluerov2RealisticConfigModelTerms
    perturbation: Bluerov2RealisticConfigPerturbation
    sampling: Bluerov2RealisticConfigSampling
    scenario: Literal["bluerov2-realistic"]
    thrusters: Bluerov2RealisticConfigThrusters
    vehicle: Bluerov2RealisticConfigVehicle

Config = Bluerov2HelixConfig | Cybership2FigureEightConfig | Bluerov2RealisticConfig
# --- end of the configuration dicts ---

class _LieGroup:
    """Operations every group type has (a typing device: the classes below do not share a base
    at run time)."""

    DOF: ClassVar[int]
    PARAMS: ClassVar[int]
    @classmethod
    def identity(cls, shape: int | list[int] | tuple[int, ...] | None = None) -> Self: ...
    @classmethod
    def exp(cls, tangent: ArrayLike) -> Self: ...  # tangent (..., DOF), rotation first
    @classmethod
    def from_array(cls, array: ArrayLike) -> Self: ...
    def as_array(self) -> F64: ...
    def log(self) -> F64: ...
    def inverse(self) -> Self: ...
    def compose(self, other: Self) -> Self: ...
    def __mul__(self, other: Self) -> Self: ...
    def rplus(self, tangent: ArrayLike) -> Self: ...
    def rminus(self, other: Self) -> F64: ...
    def adjoint_matrix(self) -> F64: ...
    def adjoint(self, tangent: ArrayLike) -> F64: ...
    def coadjoint_matrix(self) -> F64: ...
    def coadjoint(self, momentum: ArrayLike) -> F64: ...
    @staticmethod
    def ad_matrix(tangent: ArrayLike) -> F64: ...
    @staticmethod
    def coad_matrix(tangent: ArrayLike) -> F64: ...
    @staticmethod
    def bracket(u: ArrayLike, v: ArrayLike) -> F64: ...
    @staticmethod
    def coad(tangent: ArrayLike, momentum: ArrayLike) -> F64: ...
    @property
    def shape(self) -> tuple[int, ...]: ...
    def __len__(self) -> int: ...
    def __getitem__(self, index: int | slice | ArrayLike | tuple[Any, ...]) -> Self: ...
    def __eq__(self, other: object) -> Any: ...  # bool for one element, a bool array for a batch
    def __ne__(self, other: object) -> Any: ...
    def __reduce__(self) -> tuple[Any, tuple[F64]]: ...
    def __copy__(self) -> Self: ...
    def __deepcopy__(self, memo: Any) -> Self: ...
    def inv(self) -> Self: ...
    @classmethod
    def concatenate(cls, elements: list[Self]) -> Self: ...
    def interpolate(self, other: Self, t: ArrayLike) -> Self: ...
    @staticmethod
    def left_jacobian(tangent: ArrayLike) -> F64: ...
    @staticmethod
    def right_jacobian(tangent: ArrayLike) -> F64: ...
    @staticmethod
    def left_jacobian_inverse(tangent: ArrayLike) -> F64: ...
    @staticmethod
    def right_jacobian_inverse(tangent: ArrayLike) -> F64: ...

class _MatrixGroup(_LieGroup):
    @overload
    def __matmul__(self, other: Self) -> Self: ...
    @overload
    def __matmul__(self, other: ArrayLike) -> F64: ...
    def act(self, points: ArrayLike) -> F64: ...
    def as_matrix(self) -> F64: ...

@final
class SO2(_MatrixGroup):
    @staticmethod
    def from_angle(angle: ArrayLike) -> SO2: ...
    @staticmethod
    def from_matrix(matrix: ArrayLike) -> SO2: ...
    def angle(self) -> F64: ...

@final
class SE2(_MatrixGroup):
    """Planar poses; tangent coordinates ``(ω, v₁, v₂)``, rotation first."""

    @staticmethod
    def exp_coords(*, omega: ArrayLike, v: ArrayLike) -> SE2: ...
    def log_coords(self) -> tuple[F64, F64]: ...
    @staticmethod
    def from_rotation_translation(rotation: SO2, translation: ArrayLike) -> SE2: ...
    @staticmethod
    def from_rotation_and_translation(rotation: SO2, translation: ArrayLike) -> SE2: ...
    @staticmethod
    def from_matrix(matrix: ArrayLike) -> SE2: ...
    def rotation(self) -> SO2: ...
    def translation(self) -> F64: ...

@final
class SO3(_MatrixGroup):
    """Rotations in 3D with the API of ``scipy.spatial.transform.Rotation`` (methods from
    ``kirchhoff._scipy_api``); tangent ``ω``."""

    @staticmethod
    def from_quat(quat: ArrayLike, scalar_first: bool = False) -> SO3: ...
    @staticmethod
    def from_matrix(matrix: ArrayLike, normalize: bool = False) -> SO3: ...
    @staticmethod
    def from_rotvec(rotvec: ArrayLike) -> SO3: ...
    @staticmethod
    def from_euler(seq: str, angles: ArrayLike, degrees: bool = False) -> SO3: ...
    @staticmethod
    def random(num: int | None = None, rng: Any = None) -> SO3: ...
    @staticmethod
    def sample_uniform(num: int | None = None, rng: Any = None) -> SO3: ...
    def as_quat(self, canonical: bool = True, scalar_first: bool = False) -> F64: ...
    def as_rotvec(self) -> F64: ...
    def as_euler(self, seq: str, degrees: bool = False) -> F64: ...
    # the compiled kernels of from_euler and as_euler (kirchhoff_lie's EulerSequence: axes 0-2)
    @staticmethod
    def _from_euler(axes: list[int], intrinsic: bool, angles: ArrayLike) -> SO3: ...
    def _as_euler(self, axes: list[int], intrinsic: bool) -> tuple[F64, bool]: ...
    def magnitude(self) -> F64: ...
    def approx_equal(self, other: SO3, atol: float | None = None, degrees: bool = False) -> Any: ...
    def mean(self, weights: ArrayLike | None = None) -> SO3: ...

@final
class SE3(_MatrixGroup):
    """Poses in 3D; tangent coordinates ``(ω, v)``, rotation first (the paper's order; jaxlie,
    manif, Sophus and Pinocchio use ``(v, ω)``: ``exp_coords(omega=..., v=...)`` names them)."""

    @staticmethod
    def exp_coords(*, omega: ArrayLike, v: ArrayLike) -> SE3: ...
    def log_coords(self) -> tuple[F64, F64]: ...
    @staticmethod
    def from_rotation_translation(rotation: SO3, translation: ArrayLike) -> SE3: ...
    @staticmethod
    def from_rotation_and_translation(rotation: SO3, translation: ArrayLike) -> SE3: ...
    @staticmethod
    def from_matrix(matrix: ArrayLike) -> SE3: ...
    def rotation(self) -> SO3: ...
    def translation(self) -> F64: ...

@final
class SO2Cotangent(_LieGroup):
    def __matmul__(self, other: Self) -> Self: ...
    @staticmethod
    def from_parts(q: SO2, p: ArrayLike) -> SO2Cotangent: ...
    def q(self) -> SO2: ...
    def p(self) -> F64: ...
    def right_error(self, desired: SO2Cotangent) -> SO2Cotangent: ...

@final
class SE2Cotangent(_LieGroup):
    def __matmul__(self, other: Self) -> Self: ...
    @staticmethod
    def from_parts(q: SE2, p: ArrayLike) -> SE2Cotangent: ...
    def q(self) -> SE2: ...
    def p(self) -> F64: ...
    def right_error(self, desired: SE2Cotangent) -> SE2Cotangent: ...

@final
class SO3Cotangent(_LieGroup):
    def __matmul__(self, other: Self) -> Self: ...
    @staticmethod
    def from_parts(q: SO3, p: ArrayLike) -> SO3Cotangent: ...
    def q(self) -> SO3: ...
    def p(self) -> F64: ...
    def right_error(self, desired: SO3Cotangent) -> SO3Cotangent: ...

@final
class SE3Cotangent(_LieGroup):
    def __matmul__(self, other: Self) -> Self: ...
    @staticmethod
    def from_parts(q: SE3, p: ArrayLike) -> SE3Cotangent: ...
    def q(self) -> SE3: ...
    def p(self) -> F64: ...
    def right_error(self, desired: SE3Cotangent) -> SE3Cotangent: ...

@final
class Inertia:
    def __init__(self, matrix: ArrayLike) -> None: ...
    @staticmethod
    def bluerov2() -> Inertia: ...
    @staticmethod
    def cybership2() -> Inertia: ...
    @property
    def dof(self) -> int: ...
    def matrix(self) -> F64: ...
    def inverse(self) -> F64: ...
    def velocity(self, momentum: ArrayLike) -> F64: ...
    def momentum(self, twist: ArrayLike) -> F64: ...
    def energy(self, momentum: ArrayLike) -> F64: ...

@final
class SE3Gains:
    def __init__(self, k_rp: ArrayLike, k_rd: ArrayLike, k_xp: ArrayLike, k_xd: ArrayLike) -> None: ...

@final
class SO3Gains:
    def __init__(self, k_rp: ArrayLike, k_rd: ArrayLike) -> None: ...

@final
class SE2Gains:
    def __init__(self, k_rp: float, k_rd: float, k_xp: ArrayLike, k_xd: ArrayLike) -> None: ...

@final
class SE3Tracker:
    def __init__(self, inertia: Inertia, gains: SE3Gains) -> None: ...
    @staticmethod
    def from_scenario(config: Config | dict[str, Any] | str | None = None) -> SE3Tracker: ...
    @overload
    def wrench(self, state: SE3Cotangent, q_d: SE3, p_d: ArrayLike, w_d: ArrayLike) -> F64: ...
    @overload
    def wrench(self, state: SE3Cotangent, q_d: Any) -> F64: ...  # q_d a kirchhoff.Desired
    @overload
    def lyapunov(self, state: SE3Cotangent, q_d: SE3, p_d: ArrayLike) -> F64: ...
    @overload
    def lyapunov(self, state: SE3Cotangent, q_d: Any) -> F64: ...
    @overload
    def dissipation(self, state: SE3Cotangent, q_d: SE3, p_d: ArrayLike) -> F64: ...
    @overload
    def dissipation(self, state: SE3Cotangent, q_d: Any) -> F64: ...
    def potential(self, q_e: SE3) -> F64: ...
    @property
    def inertia(self) -> Inertia: ...

@final
class SO3Tracker:
    def __init__(self, inertia: Inertia, gains: SO3Gains) -> None: ...
    @overload
    def wrench(self, state: SO3Cotangent, q_d: SO3, p_d: ArrayLike, w_d: ArrayLike) -> F64: ...
    @overload
    def wrench(self, state: SO3Cotangent, q_d: Any) -> F64: ...  # q_d a kirchhoff.Desired
    @overload
    def lyapunov(self, state: SO3Cotangent, q_d: SO3, p_d: ArrayLike) -> F64: ...
    @overload
    def lyapunov(self, state: SO3Cotangent, q_d: Any) -> F64: ...
    @overload
    def dissipation(self, state: SO3Cotangent, q_d: SO3, p_d: ArrayLike) -> F64: ...
    @overload
    def dissipation(self, state: SO3Cotangent, q_d: Any) -> F64: ...
    def potential(self, q_e: SO3) -> F64: ...
    @property
    def inertia(self) -> Inertia: ...

@final
class SE2Tracker:
    def __init__(self, inertia: Inertia, gains: SE2Gains) -> None: ...
    @staticmethod
    def from_scenario(config: Config | dict[str, Any] | str | None = None) -> SE2Tracker: ...
    @overload
    def wrench(self, state: SE2Cotangent, q_d: SE2, p_d: ArrayLike, w_d: ArrayLike) -> F64: ...
    @overload
    def wrench(self, state: SE2Cotangent, q_d: Any) -> F64: ...  # q_d a kirchhoff.Desired
    @overload
    def lyapunov(self, state: SE2Cotangent, q_d: SE2, p_d: ArrayLike) -> F64: ...
    @overload
    def lyapunov(self, state: SE2Cotangent, q_d: Any) -> F64: ...
    @overload
    def dissipation(self, state: SE2Cotangent, q_d: SE2, p_d: ArrayLike) -> F64: ...
    @overload
    def dissipation(self, state: SE2Cotangent, q_d: Any) -> F64: ...
    def potential(self, q_e: SE2) -> F64: ...
    @property
    def inertia(self) -> Inertia: ...

@final
class Allocator:
    def __init__(self, config: Config | dict[str, Any] | str | None = None) -> None: ...
    def allocate(self, wrench: ArrayLike) -> tuple[F64, F64, Bools]: ...
    def wrench(self, thrusts: ArrayLike) -> F64: ...
    def bounds(self) -> tuple[F64, F64]: ...
    def matrix(self) -> F64: ...

@final
class BatchEnv:
    def __init__(
        self,
        num_envs: int,
        config: Config | dict[str, Any] | str | None = None,
        action: str = "wrench",
        dt: float = 0.01,
        substeps: int = 1,
        seed: int = 0,
        max_angle: float = ...,
        max_position: float = 1.0,
        max_momentum: float = 0.0,
        divergence: float = 1e6,
        autoreset: bool = True,
    ) -> None: ...
    @property
    def num_envs(self) -> int: ...
    @property
    def action_dim(self) -> int: ...
    def action_bounds(self) -> tuple[F64, F64]: ...
    def reset(self, seed: int | None = None, mask: list[bool] | None = None) -> F64: ...
    def step(self, actions: ArrayLike) -> tuple[F64, F64, Bools, Bools]: ...
    def state(self) -> SE3Cotangent: ...
    def time(self) -> F64: ...
    def tracker_wrench(self) -> F64: ...

def helix(t: ArrayLike, config: Config | dict[str, Any] | str | None = None) -> tuple[SE3, F64, F64, F64]: ...
def figure_eight(t: ArrayLike, config: Config | dict[str, Any] | str | None = None) -> tuple[SE2, F64, F64, F64]: ...
def scenarios() -> list[tuple[str, str]]: ...
def default_config_json(name: str) -> str: ...
def simulate_json(config_json: str | None = None, max_steps: float = 1e10) -> tuple[dict[str, F64], str, str, str | None]: ...
def sweep_json(spec_json: str) -> dict[str, Any]: ...
def fields(function: str) -> list[tuple[str, list[int], str, str]]: ...
def call(function: str, args: list[ArrayLike], dtype: str = "float64", lanes: int = 0) -> list[Any]: ...
