//! `load_cycle SO GUID N`: load the FMU library `SO` with `dlopen`, instantiate it (GUID `GUID`,
//! no logger), free the instance and `dlclose` the library, `N` times; print the resident set size
//! before and after (kB). The leak test runs it under valgrind; `dlclose` must leave nothing behind.

use std::ffi::{CString, c_char, c_int, c_void};

/// fmi2CallbackFunctions with every callback NULL (the layer accepts a NULL logger).
#[repr(C)]
struct Callbacks {
    logger: *const c_void,
    allocate_memory: *const c_void,
    free_memory: *const c_void,
    step_finished: *const c_void,
    component_environment: *mut c_void,
}

type Instantiate = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const Callbacks,
    c_int,
    c_int,
) -> *mut c_void;
type FreeInstance = unsafe extern "C" fn(*mut c_void);

fn rss_kb() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmRSS:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse().ok())
        })
        .unwrap_or(0)
}

fn cycle(so: &CString, guid: &CString) {
    let name = CString::new("cycle").unwrap();
    let cb = Callbacks {
        logger: std::ptr::null(),
        allocate_memory: std::ptr::null(),
        free_memory: std::ptr::null(),
        step_finished: std::ptr::null(),
        component_environment: std::ptr::null_mut(),
    };
    // SAFETY: dlopen/dlsym/dlclose with NUL-terminated names; the two symbols are the FMI 2.0
    // functions with the declared C signatures; the instance is freed before the library is closed.
    unsafe {
        let h = libc::dlopen(so.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL);
        assert!(!h.is_null(), "dlopen {so:?} failed");
        let inst = libc::dlsym(h, c"fmi2Instantiate".as_ptr());
        let free = libc::dlsym(h, c"fmi2FreeInstance".as_ptr());
        assert!(!inst.is_null() && !free.is_null(), "the FMI symbols");
        let inst: Instantiate = std::mem::transmute(inst);
        let free: FreeInstance = std::mem::transmute(free);
        let c = inst(name.as_ptr(), 1, guid.as_ptr(), std::ptr::null(), &cb, 0, 0);
        assert!(!c.is_null(), "fmi2Instantiate returned NULL");
        free(c);
        assert_eq!(libc::dlclose(h), 0, "dlclose");
    }
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    if a.len() != 4 {
        eprintln!("usage: load_cycle SO GUID N");
        std::process::exit(2);
    }
    let so = CString::new(a[1].as_str()).unwrap();
    let guid = CString::new(a[2].as_str()).unwrap();
    let n: usize = a[3].parse().expect("N");
    // Warm up: the allocator's arenas and the loader's caches reach their size.
    for _ in 0..n.min(10) {
        cycle(&so, &guid);
    }
    let before = rss_kb();
    for _ in 0..n {
        cycle(&so, &guid);
    }
    println!("rss_kb {before} {}", rss_kb());
}
