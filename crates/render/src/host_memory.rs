//! The host allocator's part in a frame on a CPU adapter.
//!
//! A CPU adapter (lavapipe, llvmpipe) bins each frame's triangles in memory its threads take from the C allocator
//! and free once the frame is drawn. glibc gives such memory back to the kernel as soon as it is free: a thread
//! arena's top once more than the trim threshold (128 KiB at first) lies free, a thread heap (64 MiB) once it is
//! empty, and a block of over 128 KiB, mapped alone, at once. So the next frame faults the same pages in again, each
//! zeroed by the kernel: 16,600 page faults a frame (65 MB) for 1,000 spheres at 1280×720. [`retain_freed_memory`]
//! keeps that memory mapped for the next frame (report/sphere_grid.md, "The allocator keeps the rasteriser's
//! memory").
//!
//! The settings are the process's, not the renderer's: an application sets them at start-up (the glint CLI, and
//! so its viewer, and the sphere-grid benchmark do), and a library does not set them behind its user's back. A GPU
//! adapter allocates little host memory per frame, so it neither gains nor loses.

/// Free memory at an arena's top that glibc keeps mapped rather than give back: well above what the rasteriser
/// frees a frame (65 MB for 1,000 spheres at 1280×720). Each arena (one per thread that allocates, up to glibc's
/// limit) keeps at most this much at its top, plus [`TOP_PAD`]; what it keeps is memory it had in use before, so it
/// bounds what the process holds by its peak use, not by time.
pub const TRIM_THRESHOLD: usize = 512 << 20;

/// Blocks up to this size come from the arenas, not a mapping of their own that is unmapped when freed: glibc's
/// largest threshold (half a 64-bit thread heap), which its own sliding threshold reaches only after freeing such a
/// block, and which setting [`TRIM_THRESHOLD`] would otherwise pin at 128 KiB.
pub const MMAP_THRESHOLD: usize = 32 << 20;

/// Extra memory an arena keeps at its top when it trims, and takes when it grows: a whole 64-bit thread heap
/// (64 MiB), so that a heap a frame emptied is kept for the next rather than unmapped (glibc unmaps an emptied heap
/// unless that would leave less than this at the arena's top). Address space only, until a frame touches it.
pub const TOP_PAD: usize = 64 << 20;

/// Sets glibc's allocator to keep the memory a CPU rasteriser frees at the end of a frame mapped for the next
/// ([`TRIM_THRESHOLD`], [`MMAP_THRESHOLD`], [`TOP_PAD`]). Returns whether the allocator took all three: only glibc
/// has the settings, and elsewhere this does nothing.
pub fn retain_freed_memory() -> bool {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        let refused = [
            (libc::M_MMAP_THRESHOLD, MMAP_THRESHOLD),
            (libc::M_TRIM_THRESHOLD, TRIM_THRESHOLD),
            (libc::M_TOP_PAD, TOP_PAD),
        ]
        .into_iter()
        .filter(|&(setting, bytes)| {
            let bytes = libc::c_int::try_from(bytes).expect("the settings fit a C int");
            // SAFETY: mallopt sets one of glibc's allocator tunables; it takes the arena lock and reads no memory
            // of ours.
            unsafe { libc::mallopt(setting, bytes) != 1 }
        })
        .count();
        refused == 0
    }
    #[cfg(not(all(target_os = "linux", target_env = "gnu")))]
    {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn glibc_takes_the_settings() {
        assert_eq!(
            retain_freed_memory(),
            cfg!(all(target_os = "linux", target_env = "gnu"))
        );
    }

    /// The page faults of the calling thread so far.
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    fn thread_page_faults() -> i64 {
        let mut usage = std::mem::MaybeUninit::<libc::rusage>::zeroed();
        // SAFETY: getrusage writes the struct it is given, which lives on this stack.
        let usage = unsafe {
            assert_eq!(libc::getrusage(libc::RUSAGE_THREAD, usage.as_mut_ptr()), 0);
            usage.assume_init()
        };
        usage.ru_minflt + usage.ru_majflt
    }

    /// As a CPU rasteriser's frame does: a thread fills 96 MiB in 64 KiB blocks (more than one arena heap holds)
    /// and a 4 MiB one (a read-back image's size), and frees them, then does it again. With the memory retained, the
    /// second round finds its pages mapped.
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    #[test]
    fn a_thread_that_frees_a_frame_of_memory_does_not_fault_it_in_again() {
        const BLOCK: usize = 64 << 10;
        const BLOCKS: usize = 1536;
        const IMAGE: usize = 4 << 20;
        assert!(retain_freed_memory());
        let second_round = std::thread::spawn(|| {
            let round = || {
                let blocks: Vec<Vec<u8>> = (0..BLOCKS).map(|_| vec![1u8; BLOCK]).collect();
                let image = vec![1u8; IMAGE];
                std::hint::black_box((&blocks, &image));
            };
            round();
            let before = thread_page_faults();
            round();
            thread_page_faults() - before
        })
        .join()
        .expect("the thread runs");
        let pages = ((BLOCK * BLOCKS + IMAGE) / 4096) as i64;
        assert!(
            second_round < pages / 100,
            "{second_round} page faults for {pages} pages"
        );
    }
}
