//! Recent results of pure functions, kept per thread, so that an update can hand back what
//! the last ones computed for the same inputs.
//!
//! During a drag most inputs hold still: the axes keep their range, and nothing about the
//! step error depends on q₁. Results are the same either way; only the work is skipped.

use std::cell::RefCell;
use std::thread::LocalKey;

/// A memo's entries, newest last. Declare one per function in a `thread_local!`.
pub(crate) type Memo<K, V> = RefCell<Vec<(K, V)>>;

/// How many results a memo keeps: enough for a value that flips back and forth.
const ENTRIES: usize = 4;

/// `compute()`, or what it returned for an equal `key` not long ago. `V` should be cheap to
/// clone (an `Rc` or a small `Copy` value).
pub(crate) fn memoised<K: PartialEq + Copy + 'static, V: Clone + 'static>(
    memo: &'static LocalKey<Memo<K, V>>,
    key: K,
    compute: impl FnOnce() -> V,
) -> V {
    memo.with(|memo| {
        if let Some((_, value)) = memo.borrow().iter().find(|(seen, _)| *seen == key) {
            return value.clone();
        }
        let value = compute();
        let mut memo = memo.borrow_mut();
        if memo.len() >= ENTRIES {
            memo.remove(0);
        }
        memo.push((key, value.clone()));
        value
    })
}
