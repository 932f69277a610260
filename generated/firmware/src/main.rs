//! Runs every generated function (f32 and f64) and the generic f32 tracker on the cases of
//! `cases.rs` on a Cortex-M4F, and prints by semihosting, one line each:
//!
//! * `value <precision> <function> <case> <hex bits…>`: the outputs, flattened (value, then
//!   Jacobian, row-major), as bit patterns (`f32` as 8 hex digits, `f64` as 16);
//! * `generic f32 control_law <case> <hex bits…>`: `Tracker::wrench` in f32;
//! * `stack <precision> <function> <bytes>`: the stack the call used, measured by painting the
//!   stack below the caller's stack pointer and finding the lowest word overwritten;
//! * `done`, then the emulator exits with status 0 (a panic prints `panic …` and exits 1).
#![no_std]
#![no_main]

#[path = "../generic.rs"]
mod generic;

use core::fmt::Write as _;
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hio};
use kirchhoff_generated::{f32 as g32, f64 as g64};

include!(concat!(env!("OUT_DIR"), "/cases.rs"));

/// After the emulator's exit request (which does not return on QEMU): wait for interrupts.
fn halt() -> ! {
    loop {
        cortex_m::asm::wfi();
    }
}

#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    if let Ok(mut out) = hio::hstdout() {
        let _ = writeln!(out, "panic {info}");
    }
    debug::exit(debug::EXIT_FAILURE);
    halt()
}

/// Output values as bit patterns.
trait Bits {
    fn write(&self, out: &mut hio::HostStream);
}
impl Bits for f32 {
    fn write(&self, out: &mut hio::HostStream) {
        let _ = write!(out, " {:08x}", self.to_bits());
    }
}
impl Bits for f64 {
    fn write(&self, out: &mut hio::HostStream) {
        let _ = write!(out, " {:016x}", self.to_bits());
    }
}
impl<T: Bits, const N: usize> Bits for [T; N] {
    fn write(&self, out: &mut hio::HostStream) {
        self.iter().for_each(|x| x.write(out));
    }
}
impl<A: Bits, B: Bits> Bits for (A, B) {
    fn write(&self, out: &mut hio::HostStream) {
        self.0.write(out);
        self.1.write(out);
    }
}

const PAINT: u32 = 0x5AA5_C33C;
/// Bytes of stack painted below the caller's stack pointer (more than any function needs).
const DEPTH: usize = 32 * 1024;

/// Calls `f(a)` out of line and returns its result with the stack it used: the bytes below
/// the stack pointer at the call down to the lowest painted word overwritten.
#[inline(never)]
fn measured<A, R>(f: fn(&A) -> R, a: &A) -> (R, usize) {
    let sp = cortex_m::register::msp::read() as usize;
    let bottom = sp - DEPTH;
    for w in (bottom..sp).step_by(4) {
        // SAFETY: RAM below the stack pointer, unused: no interrupt is enabled
        unsafe { core::ptr::write_volatile(w as *mut u32, PAINT) };
    }
    let r = core::hint::black_box(f)(core::hint::black_box(a));
    let mut lowest = sp;
    for w in (bottom..sp).step_by(4) {
        // SAFETY: as above
        if unsafe { core::ptr::read_volatile(w as *const u32) } != PAINT {
            lowest = w;
            break;
        }
    }
    (r, sp - lowest)
}

/// For each function and precision, an out-of-line wrapper with an unmangled name
/// (`footprint_f32_control_law`): its code is the generated function's, inlined, so the
/// symbol's size in the ELF is the function's flash size; the firmware calls it through a
/// function pointer to measure its stack.
macro_rules! wrappers {
    ($($name:ident: $m:ident, $args:ident, $f:ident, $out:ty;)*) => {$(
        #[inline(never)]
        #[unsafe(no_mangle)]
        fn $name(a: &$m::$args) -> $out {
            $m::$f(a)
        }
    )*};
}

wrappers! {
    footprint_f32_control_law: g32, TrackingArgs, control_law, [f32; 6];
    footprint_f32_control_law_jacobian: g32, TrackingArgs, control_law_jacobian, ([f32; 6], [[f32; 12]; 6]);
    footprint_f32_lyapunov: g32, LyapunovArgs, lyapunov, f32;
    footprint_f32_lyapunov_gradient: g32, LyapunovArgs, lyapunov_gradient, (f32, [f32; 12]);
    footprint_f32_closed_loop: g32, TrackingArgs, closed_loop, [f32; 12];
    footprint_f32_closed_loop_jacobian: g32, TrackingArgs, closed_loop_jacobian, ([f32; 12], [[f32; 12]; 12]);
    footprint_f32_planar_law: g32, PlanarArgs, planar_law, [f32; 3];
    footprint_f32_planar_law_jacobian: g32, PlanarArgs, planar_law_jacobian, ([f32; 3], [[f32; 6]; 3]);
    footprint_f64_control_law: g64, TrackingArgs, control_law, [f64; 6];
    footprint_f64_control_law_jacobian: g64, TrackingArgs, control_law_jacobian, ([f64; 6], [[f64; 12]; 6]);
    footprint_f64_lyapunov: g64, LyapunovArgs, lyapunov, f64;
    footprint_f64_lyapunov_gradient: g64, LyapunovArgs, lyapunov_gradient, (f64, [f64; 12]);
    footprint_f64_closed_loop: g64, TrackingArgs, closed_loop, [f64; 12];
    footprint_f64_closed_loop_jacobian: g64, TrackingArgs, closed_loop_jacobian, ([f64; 12], [[f64; 12]; 12]);
    footprint_f64_planar_law: g64, PlanarArgs, planar_law, [f64; 3];
    footprint_f64_planar_law_jacobian: g64, PlanarArgs, planar_law_jacobian, ([f64; 3], [[f64; 6]; 3]);
}

macro_rules! run {
    ($out:ident, $case:expr, $m:ident, $p:literal, $args:ident, $table:ident, $f:ident, $w:ident) => {{
        let s = $table[$case].map(|b| f64::from_bits(b) as _);
        let a = $m::$args::from_storage(&s);
        let (v, stack) = measured($w, &a);
        let _ = write!($out, "value {} {} {}", $p, stringify!($f), $case);
        v.write(&mut $out);
        let _ = writeln!($out);
        if $case == 0 {
            let _ = writeln!($out, "stack {} {} {}", $p, stringify!($f), stack);
        }
    }};
}

macro_rules! all {
    ($out:ident, $case:expr, $m:ident, $p:literal, [$($args:ident, $table:ident, $f:ident, $w:ident);*]) => {
        $(run!($out, $case, $m, $p, $args, $table, $f, $w);)*
    };
}

#[entry]
fn main() -> ! {
    let Ok(mut out) = hio::hstdout() else {
        debug::exit(debug::EXIT_FAILURE);
        halt()
    };
    for case in 0..TRACKING.len() {
        all!(out, case, g32, "f32", [
            TrackingArgs, TRACKING, control_law, footprint_f32_control_law;
            TrackingArgs, TRACKING, control_law_jacobian, footprint_f32_control_law_jacobian;
            LyapunovArgs, LYAPUNOV, lyapunov, footprint_f32_lyapunov;
            LyapunovArgs, LYAPUNOV, lyapunov_gradient, footprint_f32_lyapunov_gradient;
            TrackingArgs, TRACKING, closed_loop, footprint_f32_closed_loop;
            TrackingArgs, TRACKING, closed_loop_jacobian, footprint_f32_closed_loop_jacobian;
            PlanarArgs, PLANAR, planar_law, footprint_f32_planar_law;
            PlanarArgs, PLANAR, planar_law_jacobian, footprint_f32_planar_law_jacobian
        ]);
        all!(out, case, g64, "f64", [
            TrackingArgs, TRACKING, control_law, footprint_f64_control_law;
            TrackingArgs, TRACKING, control_law_jacobian, footprint_f64_control_law_jacobian;
            LyapunovArgs, LYAPUNOV, lyapunov, footprint_f64_lyapunov;
            LyapunovArgs, LYAPUNOV, lyapunov_gradient, footprint_f64_lyapunov_gradient;
            TrackingArgs, TRACKING, closed_loop, footprint_f64_closed_loop;
            TrackingArgs, TRACKING, closed_loop_jacobian, footprint_f64_closed_loop_jacobian;
            PlanarArgs, PLANAR, planar_law, footprint_f64_planar_law;
            PlanarArgs, PLANAR, planar_law_jacobian, footprint_f64_planar_law_jacobian
        ]);
        let s = TRACKING[case].map(|b| f64::from_bits(b) as f32);
        let w = generic::generic_wrench(&g32::TrackingArgs::from_storage(&s));
        let _ = write!(out, "generic f32 control_law {case}");
        w.write(&mut out);
        let _ = writeln!(out);
    }
    let _ = writeln!(out, "done");
    debug::exit(debug::EXIT_SUCCESS);
    halt()
}
