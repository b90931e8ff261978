//! The module's memory allocator: free lists of power-of-two blocks.
//!
//! The standard allocator for `wasm32-unknown-unknown` (dlmalloc) is about
//! 7 KB of the module. The widget's allocations are small strings and vectors
//! rebuilt on every update, in a steady pattern, on one thread, so a block
//! freed now is wanted again by the next update at the same size. Each request
//! is rounded up to a power of two; a freed block goes on its size's list and
//! is handed out again before any new memory is taken. Allocation and freeing
//! are a few instructions; nothing is ever merged or given back, which a wasm
//! memory cannot do anyway.

#![allow(unsafe_code)] // A global allocator is an `unsafe impl` over raw memory.

use core::alloc::{GlobalAlloc, Layout};
use core::cell::UnsafeCell;
use core::ptr::null_mut;

/// The WebAssembly page size.
const PAGE: usize = 65_536;
/// The smallest block, 16 bytes: room for the free list's link.
const SMALLEST_CLASS: u32 = 4;
/// Blocks of 2^0 … 2^31 bytes; a wasm32 address space has no larger one.
const CLASSES: usize = 32;

struct Heap {
    /// The first free block of each size, linked through their first word.
    free: [*mut u8; CLASSES],
    /// Unused memory taken from the page allocator: `next..end`.
    next: usize,
    end: usize,
}

/// The allocator. The module is single-threaded (no `atomics` target
/// feature), which is what makes the unsynchronised cell sound.
pub(crate) struct PowerOfTwoBlocks(UnsafeCell<Heap>);

// A build with threads would need a lock here.
#[cfg(target_feature = "atomics")]
compile_error!("the widget's allocator assumes one thread; build without the `atomics` feature");

// SAFETY: wasm32-unknown-unknown without the atomics feature runs one thread.
unsafe impl Sync for PowerOfTwoBlocks {}

impl PowerOfTwoBlocks {
    pub(crate) const fn new() -> PowerOfTwoBlocks {
        PowerOfTwoBlocks(UnsafeCell::new(Heap {
            free: [null_mut(); CLASSES],
            next: 0,
            end: 0,
        }))
    }
}

/// The size class of a request: blocks of 2^class bytes, aligned to their
/// size up to a page, serve any alignment up to their size (and up to a page;
/// a larger alignment is refused).
fn class_of(layout: Layout) -> usize {
    let size = layout.size().max(layout.align()).max(1 << SMALLEST_CLASS);
    size.next_power_of_two().trailing_zeros() as usize
}

impl Heap {
    /// A block of 2^class bytes from unused memory, growing the memory when
    /// needed. Null when the browser refuses more memory.
    fn carve(&mut self, class: usize) -> *mut u8 {
        let size = 1usize << class;
        let align = size.min(PAGE);
        loop {
            let fits = self
                .next
                .checked_add(align - 1)
                .map(|unaligned| unaligned & !(align - 1))
                .and_then(|start| Some((start, start.checked_add(size)?)))
                .filter(|&(_, end)| end <= self.end);
            if let Some((start, end)) = fits {
                self.next = end;
                return start as *mut u8;
            }
            let pages = size.div_ceil(PAGE);
            let previous = core::arch::wasm32::memory_grow(0, pages);
            if previous == usize::MAX {
                return null_mut();
            }
            // The pages that end a full 4 GiB memory end at 2³², one past what `usize`
            // holds here: they are given up rather than let the arithmetic wrap.
            let Some((base, end)) = previous
                .checked_mul(PAGE)
                .and_then(|base| Some((base, base.checked_add(pages * PAGE)?)))
            else {
                return null_mut();
            };
            // Memory grown by someone else since: start afresh at the new pages.
            if base != self.end {
                self.next = base;
            }
            self.end = end;
        }
    }
}

// SAFETY: every block handed out is `2^class_of(layout)` bytes, at least
// `layout.size()`, aligned to at least `layout.align()`, and owned by nobody
// else until it is freed with the same layout (GlobalAlloc's contract), when it
// goes back on the list of that same class.
unsafe impl GlobalAlloc for PowerOfTwoBlocks {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // Blocks are aligned to their size only up to a page.
        if layout.align() > PAGE {
            return null_mut();
        }
        // SAFETY: one thread, and no reference into the heap outlives a call.
        let heap = unsafe { &mut *self.0.get() };
        let class = class_of(layout);
        let head = heap.free[class];
        if head.is_null() {
            return heap.carve(class);
        }
        // SAFETY: a free block's first word holds the next free block.
        heap.free[class] = unsafe { head.cast::<*mut u8>().read() };
        head
    }

    unsafe fn dealloc(&self, block: *mut u8, layout: Layout) {
        // SAFETY: as in `alloc`.
        let heap = unsafe { &mut *self.0.get() };
        let class = class_of(layout);
        // SAFETY: the block is at least 16 bytes, aligned for a pointer, and ours again.
        unsafe { block.cast::<*mut u8>().write(heap.free[class]) };
        heap.free[class] = block;
    }

    unsafe fn realloc(&self, block: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: the caller guarantees a valid size for this alignment.
        let new_layout = unsafe { Layout::from_size_align_unchecked(new_size, layout.align()) };
        // A string that grows within its block stays where it is.
        if class_of(new_layout) == class_of(layout) {
            return block;
        }
        // SAFETY: as in `alloc`; the old block is valid for `layout.size()` bytes.
        unsafe {
            let moved = self.alloc(new_layout);
            if !moved.is_null() {
                core::ptr::copy_nonoverlapping(block, moved, layout.size().min(new_size));
                self.dealloc(block, layout);
            }
            moved
        }
    }
}
