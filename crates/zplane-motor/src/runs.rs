//! How many times each derivation ran, for the tests that show that a
//! [`Study`](crate::Study) derives every problem once.
//!
//! [`record`] counts, per thread, in test builds of this crate only; in every
//! other build it is an empty function the compiler removes.

/// Records one run of the derivation `what` (`"B-1"`, `"expm(T)"`, …).
#[inline]
pub(crate) fn record(what: &'static str) {
    #[cfg(test)]
    counts::RUNS.with(|r| *r.borrow_mut().entry(what).or_default() += 1);
    let _ = what;
}

#[cfg(test)]
pub(crate) mod counts {
    use std::cell::RefCell;
    use std::collections::BTreeMap;

    thread_local! {
        pub(super) static RUNS: RefCell<BTreeMap<&'static str, usize>> =
            const { RefCell::new(BTreeMap::new()) };
    }

    /// The counts recorded on this thread since the last call, which resets them.
    pub(crate) fn take() -> BTreeMap<&'static str, usize> {
        RUNS.with(|r| std::mem::take(&mut *r.borrow_mut()))
    }
}
