//! Items filed under small integer keys in one flat array (compressed rows): cheaper than a
//! vector per key when there are hundreds of thousands of keys.

/// Key `k` owns `items[start[k]..start[k + 1]]`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Flat {
    pub start: Vec<u32>,
    pub items: Vec<u32>,
}

impl Flat {
    /// Files the `(key, item)` pairs that `pairs` yields (it is called twice: once to count,
    /// once to fill), for keys below `n`. Per key, items keep the order they were given in.
    pub fn file<I: Iterator<Item = (u32, u32)>>(n: usize, pairs: impl Fn() -> I) -> Flat {
        Flat::file_from(n, |put| pairs().for_each(|(key, item)| put(key, item)))
    }

    /// [`Flat::file`] with the pairs handed to `put` by `emit` (called twice): for callers
    /// whose pairs come from nested loops. Nested `flat_map`s over small arrays there made
    /// valgrind report uninitialised reads in the iterator adapters' state (memcheck in the C
    /// harness), which plain loops do not.
    pub fn file_from(n: usize, emit: impl Fn(&mut dyn FnMut(u32, u32))) -> Flat {
        let mut start = vec![0u32; n + 1];
        emit(&mut |key, _| start[key as usize + 1] += 1);
        for k in 0..n {
            start[k + 1] += start[k];
        }
        let mut fill = start.clone();
        let mut items = vec![0u32; start[n] as usize];
        emit(&mut |key, item| {
            items[fill[key as usize] as usize] = item;
            fill[key as usize] += 1;
        });
        Flat { start, items }
    }

    pub fn of(&self, k: usize) -> &[u32] {
        &self.items[self.start[k] as usize..self.start[k + 1] as usize]
    }

    /// The lists `rows`, key by key (for tests that make or edit diagrams by hand).
    #[cfg(test)]
    pub fn from_rows(rows: &[Vec<u32>]) -> Flat {
        let mut start = vec![0u32];
        start.extend(rows.iter().scan(0u32, |at, row| {
            *at += row.len() as u32;
            Some(*at)
        }));
        Flat { start, items: rows.concat() }
    }

    #[cfg(test)]
    pub fn rows(&self) -> Vec<Vec<u32>> {
        (0..self.start.len() - 1).map(|k| self.of(k).to_vec()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::Flat;

    #[test]
    fn files_items_by_key_in_order() {
        let pairs = [(2u32, 10u32), (0, 11), (2, 12), (2, 13)];
        let flat = Flat::file(4, || pairs.iter().copied());
        assert_eq!(flat.of(0), &[11]);
        assert!(flat.of(1).is_empty() && flat.of(3).is_empty());
        assert_eq!(flat.of(2), &[10, 12, 13]);
        assert_eq!(flat.start, vec![0, 1, 1, 4, 4]);
        assert_eq!(Flat::from_rows(&flat.rows()), flat);
    }
}
