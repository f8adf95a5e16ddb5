//! The Gauss-Seidel stepping order, derived from the connections.
//!
//! The component graph has an edge u -> v when an output of u drives an input of v. Its strongly
//! connected components (Tarjan) are ordered topologically, so that every edge between two of them
//! points forward: a component then steps after every component that feeds it and sees their
//! outputs of the *same* step (no lag). Ready SCCs are taken lowest SSD position first.
//!
//! Inside a cycle some edge must point backward, and such an edge carries a one-step lag. The order
//! inside an SCC of up to [`EXACT_LIMIT`] components is the one with the fewest backward edges
//! (distinct component pairs); among equally good orders the lexicographically smallest sequence
//! of SSD positions wins. Larger SCCs keep SSD order. The result is deterministic and is printed with
//! `--verbose`, together with the lagged edges.

/// SCCs up to this size are ordered by exhaustive search (8! = 40320 permutations).
pub const EXACT_LIMIT: usize = 8;

/// The stepping order and the edges that are lagged in it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Order {
    /// Component indices in stepping order.
    pub order: Vec<usize>,
    /// Edges (u, v) with v stepping before or as u (including self-loops): the input of v sees u's
    /// output of the previous step.
    pub lagged: Vec<(usize, usize)>,
}

/// Tarjan's SCCs (iterative); each SCC's members in ascending index order.
fn sccs(n: usize, adj: &[Vec<usize>]) -> Vec<Vec<usize>> {
    let mut index = vec![usize::MAX; n];
    let mut low = vec![0; n];
    let mut on_stack = vec![false; n];
    let mut stack = Vec::new();
    let mut out = Vec::new();
    let mut next = 0;
    for root in 0..n {
        if index[root] != usize::MAX {
            continue;
        }
        // (node, next child position)
        let mut call: Vec<(usize, usize)> = vec![(root, 0)];
        index[root] = next;
        low[root] = next;
        next += 1;
        stack.push(root);
        on_stack[root] = true;
        while let Some(&mut (v, ref mut pos)) = call.last_mut() {
            if *pos < adj[v].len() {
                let w = adj[v][*pos];
                *pos += 1;
                if index[w] == usize::MAX {
                    index[w] = next;
                    low[w] = next;
                    next += 1;
                    stack.push(w);
                    on_stack[w] = true;
                    call.push((w, 0));
                } else if on_stack[w] {
                    low[v] = low[v].min(index[w]);
                }
            } else {
                call.pop();
                if let Some(&(u, _)) = call.last() {
                    low[u] = low[u].min(low[v]);
                }
                if low[v] == index[v] {
                    let mut comp = Vec::new();
                    while let Some(w) = stack.pop() {
                        on_stack[w] = false;
                        comp.push(w);
                        if w == v {
                            break;
                        }
                    }
                    comp.sort_unstable();
                    out.push(comp);
                }
            }
        }
    }
    out
}

/// Next permutation in lexicographic order; false after the last one.
fn next_permutation(p: &mut [usize]) -> bool {
    if p.len() < 2 {
        return false;
    }
    let mut i = p.len() - 1;
    while i > 0 && p[i - 1] >= p[i] {
        i -= 1;
    }
    if i == 0 {
        return false;
    }
    let mut j = p.len() - 1;
    while p[j] <= p[i - 1] {
        j -= 1;
    }
    p.swap(i - 1, j);
    p[i..].reverse();
    true
}

/// Order the members of one SCC (ascending indices given) to minimise backward edges.
fn order_scc(members: &[usize], edges: &[(usize, usize)]) -> Vec<usize> {
    if members.len() <= 1 || members.len() > EXACT_LIMIT {
        return members.to_vec();
    }
    let inner: Vec<(usize, usize)> = edges
        .iter()
        .copied()
        .filter(|(u, v)| u != v && members.contains(u) && members.contains(v))
        .collect();
    let mut perm = members.to_vec();
    let mut best = perm.clone();
    let mut best_cost = usize::MAX;
    let mut pos = vec![0usize; members.iter().max().map_or(0, |m| m + 1)];
    loop {
        for (i, &m) in perm.iter().enumerate() {
            pos[m] = i;
        }
        let cost = inner.iter().filter(|(u, v)| pos[*u] > pos[*v]).count();
        if cost < best_cost {
            best_cost = cost;
            best.clone_from(&perm);
        }
        if !next_permutation(&mut perm) {
            break;
        }
    }
    best
}

/// Compute the Gauss-Seidel order of `n` components connected by `edges` (u drives v; duplicates
/// allowed).
pub fn gauss_seidel(n: usize, edges: &[(usize, usize)]) -> Order {
    let mut uniq: Vec<(usize, usize)> = edges.to_vec();
    uniq.sort_unstable();
    uniq.dedup();
    let mut adj = vec![Vec::new(); n];
    for &(u, v) in &uniq {
        adj[u].push(v);
    }
    let comps = sccs(n, &adj);
    let mut scc_of = vec![0; n];
    for (i, c) in comps.iter().enumerate() {
        for &m in c {
            scc_of[m] = i;
        }
    }
    // Kahn on the condensation, lowest SSD position among ready SCCs first.
    let k = comps.len();
    let mut indeg = vec![0usize; k];
    let mut cadj = vec![Vec::new(); k];
    for &(u, v) in &uniq {
        let (a, b) = (scc_of[u], scc_of[v]);
        if a != b && !cadj[a].contains(&b) {
            cadj[a].push(b);
            indeg[b] += 1;
        }
    }
    let mut done = vec![false; k];
    let mut order = Vec::with_capacity(n);
    for _ in 0..k {
        let Some(next) = (0..k)
            .filter(|&c| !done[c] && indeg[c] == 0)
            .min_by_key(|&c| comps[c][0])
        else {
            break; // unreachable: the condensation is acyclic
        };
        done[next] = true;
        for &b in &cadj[next] {
            indeg[b] -= 1;
        }
        order.extend(order_scc(&comps[next], &uniq));
    }
    let mut pos = vec![0; n];
    for (i, &m) in order.iter().enumerate() {
        pos[m] = i;
    }
    let lagged = uniq
        .into_iter()
        .filter(|(u, v)| pos[*u] >= pos[*v])
        .collect();
    Order { order, lagged }
}

/// A user-given stepping order, with the edges it lags.
pub fn with_order(order: Vec<usize>, edges: &[(usize, usize)]) -> Order {
    let mut uniq: Vec<(usize, usize)> = edges.to_vec();
    uniq.sort_unstable();
    uniq.dedup();
    let mut pos = vec![0; order.len()];
    for (i, &m) in order.iter().enumerate() {
        pos[m] = i;
    }
    let lagged = uniq
        .into_iter()
        .filter(|(u, v)| pos[*u] >= pos[*v])
        .collect();
    Order { order, lagged }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_given_order_lags_exactly_its_backward_edges() {
        let o = with_order(vec![2, 0, 1], &[(0, 1), (1, 2), (2, 0)]);
        assert_eq!(o.order, vec![2, 0, 1]);
        assert_eq!(o.lagged, vec![(1, 2)]);
    }

    #[test]
    fn chain_is_sorted_topologically() {
        // SSD order c(0), b(1), a(2); edges a->b->c.
        let o = gauss_seidel(3, &[(2, 1), (1, 0)]);
        assert_eq!(o.order, vec![2, 1, 0]);
        assert!(o.lagged.is_empty());
    }

    #[test]
    fn two_cycle_keeps_ssd_order_and_lags_the_closing_edge() {
        let o = gauss_seidel(2, &[(0, 1), (1, 0), (1, 0)]);
        assert_eq!(o.order, vec![0, 1]);
        assert_eq!(o.lagged, vec![(1, 0)]);
    }

    #[test]
    fn cycle_order_minimises_backward_edges() {
        // Ring 0 -> 2 -> 1 -> 0 (SSD order would lag two edges: 2->1 and 1->0).
        let o = gauss_seidel(3, &[(0, 2), (2, 1), (1, 0)]);
        assert_eq!(o.order, vec![0, 2, 1]);
        assert_eq!(o.lagged, vec![(1, 0)]);
    }

    #[test]
    fn independent_parts_and_self_loops() {
        // 3 -> 0, 1 alone with a self-loop, 2 alone.
        let o = gauss_seidel(4, &[(3, 0), (1, 1)]);
        assert_eq!(o.order, vec![1, 2, 3, 0]);
        assert_eq!(o.lagged, vec![(1, 1)]);
    }

    #[test]
    fn landing_like_loop_with_feeders() {
        // 0 feeds the loop 1 <-> 2, which feeds 3.
        let o = gauss_seidel(4, &[(0, 1), (1, 2), (2, 1), (2, 3)]);
        assert_eq!(o.order, vec![0, 1, 2, 3]);
        assert_eq!(o.lagged, vec![(2, 1)]);
    }

    #[test]
    fn permutations_are_enumerated_in_order() {
        let mut p = vec![0, 1, 2];
        let mut all = vec![p.clone()];
        while next_permutation(&mut p) {
            all.push(p.clone());
        }
        assert_eq!(all.len(), 6);
        assert_eq!(all[1], vec![0, 2, 1]);
        assert_eq!(all[5], vec![2, 1, 0]);
    }
}
