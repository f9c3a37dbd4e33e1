"""Hostile variants of the HDF5 files csm reads, for hostile_inputs.py: each is (label,
mutation, must_refuse), the mutation editing an open copy of a valid file in place.

Structural variants of every dataset (removed, reshaped, retyped, shortened, lengthened,
emptied, made scalar, declared 10^10 long with no data) and group (removed, duplicated), and of
every attribute (removed, retyped, out of range). Rewritten datasets keep the Fletcher32
checksum of the original, so that the reader's deeper checks are what refuses them. The
semantic variants (NaN and Inf in states, grains overlapping or far outside the cell, a
degenerate cell, 10^9 grains declared, bad contacts and settings, absurd macro states, hostile
scene texts) are hostile_states.py's."""
import h5py
import numpy as np

HUGE = 10**10  # elements declared by an inflated dataset: 80 GB of float64, stored as nothing


def rewrite(f, name, data):
    """Replaces dataset `name` by `data`, keeping its attributes and (when non-empty) a
    chunked layout with a Fletcher32 checksum, as csm writes."""
    attrs = dict(f[name].attrs)
    del f[name]
    data = np.asarray(data)
    if data.ndim == 0 or data.size == 0:
        f.create_dataset(name, data=data)
    else:
        f.create_dataset(name, data=data, chunks=True, fletcher32=True)
    for key, value in attrs.items():
        f[name].attrs[key] = value


def declare_huge(f, name, length=HUGE, keep=True):
    """Makes dataset `name` `length` elements long without storing them (a sparse chunked
    dataset of a small file), keeping its data in front when `keep`."""
    old = f[name][()]
    del f[name]
    shape = (length,) + old.shape[1:]
    dataset = f.create_dataset(name, shape=shape, dtype=old.dtype, chunks=(8192,) + old.shape[1:],
                               fletcher32=True)
    if keep and old.size:
        dataset[:old.shape[0]] = old


def _structural(name, data):
    """(what, new data) rewrites of one dataset."""
    out = [("reshaped to 2D", data.reshape(-1, 1)), ("emptied", data[:0])]
    if data.size > 1:
        out += [("shortened", data[:-1]), ("reshaped to rows of 2", data[:data.size // 2 * 2]
                                           .reshape(-1, 2))]
    out += [("lengthened", np.concatenate([data, data[-1:]]) if data.ndim else data),
            ("made scalar", data.flat[0] if data.size else np.float64(0)),
            ("retyped float32", data.astype(np.float32)),
            ("retyped int8", data.astype(np.int8) if data.dtype.kind != "f" else
             np.nan_to_num(data).clip(-100, 100).astype(np.int8)),
            ("retyped to strings", data.astype("S24")),
            ("retyped complex", data.astype(np.complex128))]
    return out


def dataset_variants(f, names, huge=True):
    """Structural variants of the datasets `names` of the open file `f`."""
    variants = []
    for name in names:
        data = f[name][()]
        variants.append((f"{name} removed", lambda g, n=name: g.__delitem__(n), False))
        for what, new in _structural(name, data):
            variants.append((f"{name} {what}", lambda g, n=name, d=new: rewrite(g, n, d), False))
        if huge and data.ndim >= 1:
            variants.append((f"{name} declared {HUGE:.0e} long",
                             lambda g, n=name: declare_huge(g, n), True))
    return variants


def group_variants(f, groups):
    """Each group removed, duplicated under another name, and linked twice."""
    variants = []
    for name in groups:
        if name not in f:
            continue
        variants += [(f"group {name} removed", lambda g, n=name: g.__delitem__(n), False),
                     (f"group {name} duplicated as {name}_copy",
                      lambda g, n=name: g.copy(n, n + "_copy"), False),
                     (f"group {name} replaced by a dataset",
                      lambda g, n=name: (g.__delitem__(n), g.create_dataset(n, data=[1.0])),
                      False)]  # refused by a reader that reads the group, not by the others
    return variants


def _set_attr(f, where, key, value):
    if key in f[where].attrs:
        del f[where].attrs[key]
    f[where].attrs[key] = value


def attribute_variants(f, where, values):
    """Each attribute of `where`: removed, then set to each of `values[key]` (or a default set)."""
    variants = []
    defaults = [b"three", 2.5, np.array([1, 2]), -1, 2**62, np.float64("nan")]
    for key in list(f[where].attrs):
        variants.append((f"{where} attribute {key} removed",
                         lambda g, w=where, k=key: g[w].attrs.__delitem__(k), False))
        for value in values.get(key, defaults):
            variants.append((f"{where} attribute {key} = {value!r}",
                             lambda g, w=where, k=key, v=value: _set_attr(g, w, k, v), False))
    return variants


def all_datasets(f, prefix=""):
    names = []
    f.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) and
                 n.startswith(prefix) else None)
    return names


def all_groups(f):
    names = []
    f.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Group) else None)
    return names
