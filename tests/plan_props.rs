//! Laws of counting and enumeration, for every order: against brute force on
//! small random posets, and against the published figures of TSPLIB's SOP
//! instances (tests/data/sop/README.md).

use asmc::plan::Poset;
use asmc::plan::count::count;
use asmc::plan::enumerate::Extensions;
use asmc::plan::sop::Sop;
use num_bigint::BigUint;
use proptest::prelude::*;

/// A random order on `n` ≤ 7 elements: each pair i < j constrained with
/// probability about `density`.
fn posets() -> impl Strategy<Value = Poset> {
    (1usize..=7).prop_flat_map(|n| {
        prop::collection::vec(0u8..100, n * n).prop_map(move |coins| {
            let mut constraints = Vec::new();
            for i in 0..n {
                for j in i + 1..n {
                    if coins[i * n + j] < 30 {
                        constraints.push((i, j));
                    }
                }
            }
            Poset::new(n, &constraints)
        })
    })
}

/// Every permutation of 0..n, in lexicographic order.
fn permutations(n: usize) -> Vec<Vec<usize>> {
    fn go(prefix: &mut Vec<usize>, used: &mut Vec<bool>, out: &mut Vec<Vec<usize>>) {
        if prefix.len() == used.len() {
            out.push(prefix.clone());
            return;
        }
        for x in 0..used.len() {
            if !used[x] {
                used[x] = true;
                prefix.push(x);
                go(prefix, used, out);
                prefix.pop();
                used[x] = false;
            }
        }
    }
    let mut out = Vec::new();
    go(&mut Vec::new(), &mut vec![false; n], &mut out);
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn enumeration_is_exactly_the_linear_extensions_in_lexicographic_order(poset in posets()) {
        let brute: Vec<Vec<usize>> = permutations(poset.len())
            .into_iter()
            .filter(|p| poset.is_linear_extension(p))
            .collect();
        let mut walk = Extensions::<u128>::new(&poset);
        let mut listed = Vec::new();
        while let Some(s) = walk.next_sequence() {
            listed.push(s.to_vec());
        }
        prop_assert_eq!(&listed, &brute);
        prop_assert_eq!(count(&poset).expect("small").sequences, BigUint::from(brute.len()));
    }

    #[test]
    fn starting_at_k_gives_the_kth_sequence(poset in posets(), k in 0usize..50) {
        let mut all = Vec::new();
        let mut walk = Extensions::<u128>::new(&poset);
        while let Some(s) = walk.next_sequence() {
            all.push(s.to_vec());
        }
        let mut from_k = Extensions::<u128>::starting_at(&poset, &BigUint::from(k)).unwrap();
        prop_assert_eq!(from_k.next_sequence().map(<[usize]>::to_vec), all.get(k).cloned());
    }

    #[test]
    fn counts_multiply_over_independent_copies(poset in posets()) {
        // Two disjoint copies: e(P + P) = e(P)² · C(2n, n).
        let n = poset.len();
        let mut constraints = Vec::new();
        for (x, preds) in poset.preds.iter().enumerate() {
            for &p in preds {
                constraints.push((p, x));
                constraints.push((p + n, x + n));
            }
        }
        let double = Poset::new(2 * n, &constraints);
        let e = count(&poset).expect("small").sequences;
        let binomial = asmc::plan::count::binomial(2 * n as u64, n as u64);
        prop_assert_eq!(count(&double).expect("small").sequences, &e * &e * binomial);
    }
}

fn sop(name: &str) -> Sop {
    let path = format!("{}/tests/data/sop/{name}.sop", env!("CARGO_MANIFEST_DIR"));
    Sop::parse(&std::fs::read_to_string(path).expect("readable")).expect("an SOP instance")
}

#[test]
fn sop_instances_count_as_published() {
    for (name, orders, downsets) in [
        ("ESC07", "252", "42"),
        ("ESC11", "3326400", "770"),
        ("ESC12", "11975040", "1106"),
        ("br17.10", "22970787840", "4658"),
        ("br17.12", "3667023360", "2610"),
        ("p43.4", "18490438420722048705120", "37922"),
        ("ry48p.4", "1415196894476144061899511840", "68658"),
        (
            "rbg109a",
            "473514555421827788953151809983466490071611163743242371989504000000",
            "15708",
        ),
    ] {
        let c = count(&sop(name).poset).expect("countable");
        assert_eq!(c.sequences.to_string(), orders, "{name}: feasible orders");
        assert_eq!(c.downsets.to_string(), downsets, "{name}: downsets");
    }
}

#[test]
fn esc07_enumerates_its_252_orders() {
    let s = sop("ESC07");
    let mut walk = Extensions::<u128>::new(&s.poset);
    let mut n = 0;
    while let Some(order) = walk.next_sequence() {
        assert!(s.poset.is_linear_extension(order));
        n += 1;
    }
    assert_eq!(n, 252);
}

/// Algorithm 5.2 exactly as the thesis states it: the cells visited by
/// diagonals, a pair deduced when some k between has CM(j, k) ≥ 2 and
/// CM(k, g) ≥ 2, checked otherwise. Returns (IM, CM, geometric checks) of
/// the parts (the table row is left out).
fn algorithm_5_2(
    n: usize,
    hit: &dyn Fn(usize, usize) -> bool,
) -> (Vec<Vec<i8>>, Vec<Vec<i8>>, usize) {
    let size = n + 1;
    let mut im = vec![vec![-9i8; size]; size];
    let mut cm = vec![vec![-9i8; size]; size];
    let mut checks = 0;
    for distance in 1..n {
        for j in 1..=n - distance {
            let g = j + distance;
            if (j + 1..g).any(|k| cm[j][k] >= 2 && cm[k][g] >= 2) {
                cm[j][g] = 2;
                im[j][g] = -1;
            } else {
                checks += 1;
                let h = hit(j - 1, g - 1);
                im[j][g] = i8::from(h);
                cm[j][g] = 3 * i8::from(h);
            }
        }
    }
    (im, cm, checks)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// The planner fills the matrices row by row with bit sets (O(n²)), and
    /// gets every cell and the number of checks the thesis' diagonal order gets.
    #[test]
    fn the_matrices_equal_algorithm_5_2_by_diagonals(
        n in 1usize..=24,
        coins in prop::collection::vec(0u8..100, 24 * 24),
        density in 5u8..60,
    ) {
        let hit = |i: usize, j: usize| coins[i * 24 + j] < density;
        let m = asmc::plan::Matrices::deduce(n, true, hit);
        let (im, cm, checks) = algorithm_5_2(n, &hit);
        prop_assert_eq!(m.geometric_checks, checks);
        for j in 1..=n {
            let (im_row, cm_row): (Vec<i8>, Vec<i8>) = (m.im_row(j).collect(), m.cm_row(j).collect());
            prop_assert_eq!(&im_row[1..], &im[j][1..], "IM row {}", j);
            prop_assert_eq!(&cm_row[1..], &cm[j][1..], "CM row {}", j);
            for g in 1..=n {
                prop_assert_eq!(m.im(j, g), im[j][g], "IM({}, {})", j, g);
                prop_assert_eq!(m.cm(j, g), cm[j][g], "CM({}, {})", j, g);
            }
        }
    }

    /// With candidates (as from the broad phase: every pair that can hit, and
    /// some that cannot), only candidates not deduced are checked, yet the
    /// cells and the number of checks are the diagonal order's: a pair neither
    /// deduced nor a candidate counts as a check that missed.
    #[test]
    fn candidates_only_give_the_matrices_of_algorithm_5_2(
        n in 1usize..=24,
        coins in prop::collection::vec(0u8..100, 24 * 24),
        density in 5u8..60,
        extra in 0u8..40,
    ) {
        let hit = |i: usize, j: usize| coins[i * 24 + j] < density;
        let candidate = |i: usize, j: usize| coins[i * 24 + j] < density + extra;
        let asked = std::cell::Cell::new(0);
        let m = asmc::plan::Matrices::deduce_among(
            n,
            true,
            |i, from| (from..n).find(|&g| candidate(i, g)),
            |i, j| {
                assert!(candidate(i, j), "({i}, {j}) is not a candidate");
                asked.set(asked.get() + 1);
                hit(i, j)
            },
            usize::MAX,
        )
        .expect("no limit");
        let (im, cm, checks) = algorithm_5_2(n, &hit);
        prop_assert_eq!(m.geometric_checks, checks);
        let pairs = (1..=n).flat_map(|j| (j + 1..=n).map(move |g| (j, g)));
        let checked_candidates = pairs
            .filter(|&(j, g)| cm[j][g] != 2 && candidate(j - 1, g - 1))
            .count();
        prop_assert_eq!(asked.get(), checked_candidates);
        for j in 1..=n {
            let (im_row, cm_row): (Vec<i8>, Vec<i8>) = (m.im_row(j).collect(), m.cm_row(j).collect());
            prop_assert_eq!(&im_row[1..], &im[j][1..], "IM row {}", j);
            prop_assert_eq!(&cm_row[1..], &cm[j][1..], "CM row {}", j);
        }
    }
}
