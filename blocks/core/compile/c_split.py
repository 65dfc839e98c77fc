"""A large loop's step split into C functions of bounded size.

A C compiler's optimiser takes time that grows faster than the size of a
function (register allocation over thousands of values live across the
step), so one ``dv_run`` for a diagram of thousands of states compiles for
minutes. Above :data:`SPLIT_LINES` lines of step, :func:`split_function`
writes the same statements into functions of at most :data:`PART_LINES`
lines each, called in order from the step loop: every value the step
computes at its top level (the temporaries, the states, the discrete states
and held outputs) lives in one work array ``W`` instead of a local, so a
part reads what an earlier one wrote. The operations, their order and the
doubles are the same (storing a double and loading it back is exact), only
where the values live changes; the compiler's time is then linear in the
number of parts.

A loop with Python callbacks (``cb``) or an FMU's interface is not split:
their C names (``cbo0``, ``U``, ``Y``, a derivative array) are tied to one
function.
"""
from __future__ import annotations

import re

from . import interp_buckets

__all__ = ["SPLIT_LINES", "PART_LINES", "split_function", "KERNEL_FLAGS", "FLAGS_MARK", "SIMD_LIBM",
           "lane_kernel", "vector_libm", "BUCKETS_MARK", "bucketed"]

#: longest step (lines) kept as one function
SPLIT_LINES = 1200
#: longest part function (lines): a compound statement (``if (...) { ... }``) is never cut
PART_LINES = 60

_TOP = "      "  # the indent of the step body's top level (c_loop's emitter)
_DECL = re.compile(r"const (?:double|int) (\w+) = ")
_NAME = re.compile(r"\b(?:t|ts\d+|v\d+|k\d+_\d+|xs\d+_\d+|x\d+|d\d+|L\d+)\b")
_LANE_CONST = re.compile(r"\bc(\d+)\b")
_PARAM = re.compile(r"\bP\[(\d+)\]")
_ASSIGN = re.compile(r"\s*(x\d+|d\d+|L\d+) = ")
_BREAK = "if (k == klast) break;"
#: a compound statement opened the same way for every lane (a sample hit, the log, a scope)
_UNIFORM = re.compile(r"(?:if \((?:LOG && )?k % \d+ == 0\)|if \(LOG\))? ?\{$")


def _statements(lines: list[str]) -> list[list[str]]:
    """The step's top-level statements, each a list of lines (a compound one whole)."""
    out: list[list[str]] = []
    depth = 0
    for line in lines:
        if depth == 0:
            out.append([])
        out[-1].append(line)
        depth += line.count("{") - line.count("}")
    return out


def _slots(statements: list[list[str]], nx: int, nd: int, nl: int) -> dict[str, str]:
    """Each top-level value's place in ``W``: states, discrete states, held outputs, then
    the temporaries in the order they are declared."""
    names = [f"x{n}" for n in range(nx)] + [f"d{i}" for i in range(nd)]
    names += [f"L{i}" for i in range(nl)]
    for st in statements:
        m = _DECL.match(st[0], len(_TOP)) if st[0].startswith(_TOP) else None
        if m and len(st) == 1:
            names.append(m.group(1))
    return {name: f"W[{i}]" for i, name in enumerate(names)}


def _rewrite(line: str, slot: dict[str, str]) -> str:
    """``line`` with the top-level values read from (and a declaration stored into) ``W``."""
    m = _DECL.match(line, len(_TOP)) if line.startswith(_TOP) else None
    if m and m.group(1) in slot:
        line = f"{_TOP}{m.group(1)} = {line[m.end():]}"
    return _NAME.sub(lambda n: slot.get(n.group(0), n.group(0)), line)


def _parts(statements: list[list[str]]) -> list[list[str] | str]:
    """Statements grouped into parts of at most PART_LINES lines; the loop's ``break``
    stays between them (a string), as it leaves the step loop."""
    parts: list[list[str] | str] = []
    current: list[str] = []
    for st in statements:
        if len(st) == 1 and st[0].strip() == _BREAK:
            if current:
                parts.append(current)
            parts.append(_BREAK)
            current = []
            continue
        if current and len(current) + len(st) > PART_LINES:
            parts.append(current)
            current = []
        current.extend(st)
    if current:
        parts.append(current)
    return parts


def split_function(head: list[str], args: str, dt_literal: str, body: list[str],
                   sizes: tuple[int, int, int], n_lane_consts: int,
                   hoisted: list[str] = ()) -> str:
    """``dv_run`` (as :mod:`blocks.core.compile.c_loop` writes it) with its step ``body`` in parts.

    ``head`` is the prelude and the types up to the function, ``args`` the unpacking
    of ``dv_args`` into locals, ``sizes`` the numbers of states, discrete states and
    held outputs, ``hoisted`` the run-constant lines (each part computes those it reads).
    Returns -3 if the work array cannot be allocated.
    """
    nx, nd, nl = sizes
    statements = _statements(body)
    slot = _slots(statements, nx, nd, nl)
    unused = ("(void)lanes; (void)X; (void)D; (void)Lh; (void)T; (void)TN; (void)LC; "
              "(void)KBAD; (void)cb; (void)rows; (void)LOG; (void)U; (void)Y; (void)klast; "
              "(void)P; (void)H;")
    out = list(head)
    calls: list[str] = []
    for i, part in enumerate(_parts(statements)):
        if isinstance(part, str):
            calls.append(f"      {part}")
            continue
        lines = [_rewrite(line, slot) for line in part]
        consts = sorted({int(c) for line in lines for c in _LANE_CONST.findall(line)
                         if int(c) < n_lane_consts})
        out += [f"__attribute__((noinline)) static int64_t dv_p{i}(double *restrict W, "
                "const int64_t k, const int64_t lane, const dv_args *a)\n{",
                "  " + args, f"  const double H = {dt_literal};", "  " + unused]
        out += [f"  const double c{c} = LC[{c} * lanes + lane];" for c in consts]
        out += _needed(hoisted, lines) + lines + ["  return -1;", "}"]
        calls.append(f"      s = dv_p{i}(W, k, lane, a); if (s != -1) {{ free(W); return s; }}")
    n_w = max(1, len(slot))
    out += ["int64_t dv_run(int64_t k0, int64_t k1, const dv_args *a)\n{", "  " + args,
            "  " + unused.replace("(void)H;", ""),
            f"  double *W = malloc({n_w} * sizeof(double));", "  if (!W) return -3;",
            "  for (int64_t lane = 0; lane < lanes; lane++) {",
            f"    for (int64_t i = 0; i < {nx}; i++) W[i] = X[lane * {nx} + i];",
            f"    for (int64_t i = 0; i < {nd}; i++) W[{nx} + i] = D[lane * {nd} + i];",
            f"    for (int64_t i = 0; i < {nl}; i++) W[{nx + nd} + i] = Lh[lane * {nl} + i];",
            "    int64_t k, s;", "    (void)s;", "    for (k = k0; k < k1; k++) {"]
    out += calls
    out += ["    }",
            f"    for (int64_t i = 0; i < {nx}; i++) X[lane * {nx} + i] = W[i];",
            f"    for (int64_t i = 0; i < {nd}; i++) D[lane * {nd} + i] = W[{nx} + i];",
            f"    for (int64_t i = 0; i < {nl}; i++) Lh[lane * {nl} + i] = W[{nx + nd} + i];",
            "  }", "  free(W);", "  return -1;", "}"]
    return "\n".join(out) + "\n"


def _needed(hoisted, lines: list[str]) -> list[str]:
    """The run-constant lines (``const double vN = ...`` on parameters) that ``lines`` read,
    with those they read in turn, in their order."""
    decl = {}
    for i, h in enumerate(hoisted):
        m = _DECL.match(h.strip())
        if m:
            decl[m.group(1)] = i
    want = {n for line in lines for n in _NAME.findall(line) if n in decl}
    for i in range(len(hoisted) - 1, -1, -1):
        text = hoisted[i].strip()
        m = _DECL.match(text)
        if m and m.group(1) in want:
            want.update(n for n in _NAME.findall(text[m.end():]) if n in decl)
    return [h for h in hoisted if (m := _DECL.match(h.strip())) and m.group(1) in want]


def _part_locals(parts, temporaries: set[str]) -> list[set[str]]:
    """For each part, the temporaries it declares that no other part reads: they stay
    local variables (registers) instead of places in the work array."""
    used: dict[str, set[int]] = {}
    for i, part in enumerate(parts):
        if not isinstance(part, str):
            for line in part:
                for name in _NAME.findall(line):
                    if name in temporaries:
                        used.setdefault(name, set()).add(i)
    out = []
    for i, part in enumerate(parts):
        mine = set()
        if not isinstance(part, str):
            for line in part:
                m = _DECL.match(line, len(_TOP)) if line.startswith(_TOP) else None
                if m and used.get(m.group(1)) == {i}:
                    mine.add(m.group(1))
        out.append(mine)
    return out


def _lane_parts(statements: list[list[str]]) -> list[list[str] | str]:
    """:func:`_parts`, with each compound statement opened the same way for every lane
    (``if (k % 10 == 0) {``) a part of its own: the kernel opens it outside the loop
    over the lanes, so that loop has no branch (which would stop the vectoriser)."""
    out: list[list[str] | str] = []
    run: list[list[str]] = []
    for st in statements:
        if len(st) > 1 and _UNIFORM.fullmatch(st[0].strip()):
            out += _parts(run)
            out.append(st)
            run = []
        else:
            run.append(st)
    return out + _parts(run)


_NESTED = re.compile(r"(\s*)const (?:double|int) (\w+) = ")


def _shared(parts) -> set[str]:
    """Temporaries declared inside a part's compound statement (a sample hit) that another
    part reads (the update at a hit reusing what the outputs at the hit computed)."""
    declared = {m.group(2): i for i, part in enumerate(parts) if not isinstance(part, str)
                for line in part[1:] if (m := _NESTED.match(line))}
    return {n for i, part in enumerate(parts) if not isinstance(part, str) for line in part
            for n in _NAME.findall(line) if declared.get(n, i) != i}


def _store(line: str, shared: set[str]) -> str:
    """A declaration of a shared temporary as an assignment (to its place in ``W``)."""
    m = _NESTED.match(line)
    return f"{m.group(1)}{m.group(2)} = {line[m.end():]}" if m and m.group(2) in shared else line


#: lanes stepped together (the work array of a tile stays in the caches)
TILE = 64

#: the first line of a lane kernel's source: the compiler options it is built with
#: (blocks.core.compile.c_compiler reads it); IEEE arithmetic kept (no fast-math,
#: no contraction), the lanes' loops vectorised for this machine; -fno-trapping-math
#: only lets the compiler compute both arms of a where (nothing reads the FP flags)
KERNEL_FLAGS = ("-O3", "-march=native", "-fopenmp-simd", "-fno-trapping-math", "-fno-math-errno")
FLAGS_MARK = "/* divesim-cflags:"
#: the second line of a lane kernel's source: the interp tables (``xp``) whose bucket
#: tables (:mod:`.interp_buckets`) follow the diagram's tables in ``T``, two each
BUCKETS_MARK = "/* divesim-buckets:"
_INTERP = re.compile(r"dv_interp_np\(([^,]+), T\[(\d+)\], T\[(\d+)\], TN\[(\d+)\]\)")


def bucketed(source: str) -> list[int]:
    """The interp tables a lane kernel's ``source`` wants bucket tables for, in order."""
    lines = source.split("\n", 2)
    if len(lines) < 2 or not lines[1].startswith(BUCKETS_MARK):
        return []
    return [int(v) for v in lines[1][len(BUCKETS_MARK):].replace("*/", "").split()]


def _bucket_loop(lines: list[str], xps: list[int], n_tables: int):
    """(the part's lines with dv_interp_nb, the loads before the lanes' loop, the
    condition every bucket table used holds), or None if the part has no interp."""
    calls = {m.group(2, 3, 4) for line in lines for m in _INTERP.finditer(line)}
    if not calls:
        return None
    name = {c: f"q{i}" for i, c in enumerate(sorted(calls))}
    pre, ok = [], []
    for (ix, ifp, rows), q in name.items():
        h = n_tables + 2 * xps.index(int(ix))
        pre.append(f"  const double *{q}x = T[{ix}], *{q}f = T[{ifp}], *{q}h = T[{h}]; "
                   f"const int32_t *{q}s = (const int32_t *)T[{h + 1}];")
        pre.append(f"  const double {q}lo = {q}x[0], {q}hi = {q}x[TN[{rows}] - 1], "
                   f"{q}f0 = {q}f[0], {q}fn = {q}f[TN[{rows}] - 1], {q}inv = {q}h[1]; "
                   f"const int {q}nb = (int){q}h[2];")
        ok.append(f"{q}h[0] != 0.0")

    def fast(m):
        q = name[m.group(2, 3, 4)]
        return (f"dv_interp_nb({m.group(1)}, {q}x, {q}f, {q}lo, {q}hi, {q}f0, {q}fn, {q}inv, "
                f"{q}nb, {q}s)")
    return [_INTERP.sub(fast, line) for line in lines], pre, " && ".join(ok)

#: libm functions glibc's libmvec has vector forms of (x86-64; glibc >= 2.35 for tanh, asin, tan)
SIMD_LIBM = ("sin", "cos", "exp", "tanh", "asin", "tan")


def _simd_decls() -> str:
    return "\n".join(["#if defined(__x86_64__) && defined(__GLIBC__) && \\",
                      "    (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 35))"]
                     + [f"#pragma omp declare simd notinbranch\nextern double {f}(double);"
                        for f in SIMD_LIBM] + ["#endif"])


def vector_libm() -> bool:
    """True where batches use :func:`lane_kernel`: x86-64 Linux with glibc >= 2.35 (libmvec
    with every function of :data:`SIMD_LIBM`), unless ``DIVESIM_SIMD_LIBM=0`` asks for the
    lane-by-lane loop (glibc's scalar functions: the single run's bits in every lane)."""
    import os
    import platform
    if os.environ.get("DIVESIM_SIMD_LIBM", "1") == "0" or platform.machine() != "x86_64":
        return False
    lib, version = platform.libc_ver()
    try:
        major, minor = (int(v) for v in version.split(".")[:2])
    except ValueError:
        return False
    return lib == "glibc" and (major, minor) >= (2, 35)


def lane_kernel(head: list[str], args: str, dt_literal: str, body: list[str],
                sizes: tuple[int, int, int], n_lane_consts: int, simd_libm: bool,
                hoisted: list[str] = (), *, n_tables: int = 0) -> str:
    """``dv_run`` of a batch with the variants innermost: at each step, each part of the
    step runs over all the lanes (a loop the compiler vectorises), every value in
    a work array (structure of arrays). The same operations per lane in
    the same order as the lane-by-lane loop; ``simd_libm`` declares :data:`SIMD_LIBM`
    for libmvec's vector forms (not the same bits as glibc's scalar ones: within a few
    ulp). The lanes go in tiles of :data:`TILE`, each stepped over the chunk before the
    next, so the work array ``W[slot * TILE + j]`` of a tile stays in the caches. A part
    with an ``np.interp`` (``n_tables``: the diagram's tables) has two loops: one with
    :data:`.interp_buckets.HELPER` (vectorised, the same bits) when the run's bucket tables
    hold, else one with the binary search."""
    nx, nd, nl = sizes
    statements = _statements(body)
    slot = {name: w.replace("]", f" * {TILE} + j]") for name, w in
            _slots(statements, nx, nd, nl).items()}
    unused = ("(void)lanes; (void)X; (void)D; (void)Lh; (void)T; (void)TN; (void)LC; "
              "(void)KBAD; (void)cb; (void)rows; (void)LOG; (void)U; (void)Y; (void)klast; "
              "(void)P; (void)H;")
    xps = sorted({int(m.group(2)) for line in body for m in _INTERP.finditer(line)})
    out = [f"{FLAGS_MARK} {' '.join(KERNEL_FLAGS)} */",
           f"{BUCKETS_MARK} {' '.join(map(str, xps))} */", *head]
    if simd_libm and SIMD_LIBM:
        out.append(_simd_decls())
    if xps:
        out.append(interp_buckets.HELPER)
    calls: list[str] = []
    parts = _lane_parts(statements)
    own = _part_locals(parts, set(slot) - set(list(slot)[:nx + nd + nl]))
    # a small step's parts are inlined into dv_run (no calls); a large one's stay
    # functions, so that the compiler's time stays linear in the parts
    keep = "" if len(body) <= SPLIT_LINES else "__attribute__((noinline)) "
    shared = _shared(parts) - set(slot)
    slot.update({name: f"W[{len(slot) + i} * {TILE} + j]" for i, name in enumerate(sorted(shared))})
    for i, part in enumerate(parts):
        if isinstance(part, str):
            calls.append(f"      {part}")
            continue
        uniform = None
        if len(part) > 1 and _UNIFORM.fullmatch(part[0].strip()) and part[-1].strip() == "}":
            uniform, part = part[0].strip(), part[1:-1]  # opened outside the lanes' loop
        here = {name: w for name, w in slot.items() if name not in own[i]}
        # what the part reads and does not write is loaded once, unconditionally, at
        # the top of the lanes' loop: a load in a branch (a where's arm) stops the vectoriser
        written = {m.group(m.lastindex) for line in part
                   for m in (_NESTED.match(line), _ASSIGN.match(line)) if m}
        preload = sorted({n for line in part for n in _NAME.findall(line)
                          if n in here and n not in written}, key=lambda n: here[n])
        loads = [f"    const double {n} = {here.pop(n)};" for n in preload]
        lines = [_rewrite(_store(line, shared), here) for line in part]
        consts = sorted({int(c) for line in lines for c in _LANE_CONST.findall(line)
                         if int(c) < n_lane_consts})
        # parameters read once, before the lanes: a read inside a branch (a clip's
        # bound) would be a conditional load, which stops the vectoriser
        params = sorted({int(j) for line in lines for j in _PARAM.findall(line)})
        lines = [_PARAM.sub(r"p\1", line) for line in lines]
        out += [f"{keep}static void dv_p{i}(double *restrict W, "
                "const int64_t k, const int64_t l0, const int64_t n, const dv_args *a)\n{",
                "  " + args, f"  const double H = {dt_literal};", "  " + unused]
        out += [f"  const double p{j} = P[{j}];" for j in params]
        out += _needed(hoisted, lines)
        if uniform:
            out.append(f"  {uniform}")
        loop = ["  #pragma omp simd", "  for (int64_t j = 0; j < n; j++) {",
                "    const int64_t lane = l0 + j;"]
        loop += [f"    const double c{c} = LC[{c} * lanes + lane];" for c in consts] + loads
        fast = _bucket_loop(lines, xps, n_tables)
        if fast is None:
            out += loop + lines + ["  }"]
        else:
            out += fast[1] + [f"  if ({fast[2]}) {{"] + loop + fast[0] + ["  }", "  } else {"]
            out += loop + lines + ["  }", "  }"]
        out += (["  }"] if uniform else []) + ["}"]
        calls.append(f"      dv_p{i}(W, k, l0, n, a);")
    n_w = max(1, len(slot))
    w = f"W[(i) * {TILE} + j]"
    out += ["int64_t dv_run(int64_t k0, int64_t k1, const dv_args *a)\n{", "  " + args,
            "  " + unused.replace("(void)H;", ""),
            f"  double *W = malloc((size_t){n_w * TILE} * sizeof(double));",
            "  if (!W) return -3;",
            f"  for (int64_t l0 = 0; l0 < lanes; l0 += {TILE}) {{",
            f"    const int64_t n = lanes - l0 < {TILE} ? lanes - l0 : {TILE};",
            "    for (int64_t j = 0; j < n; j++) {", "      const int64_t lane = l0 + j;",
            f"      for (int64_t i = 0; i < {nx}; i++) {w} = X[lane * {nx} + i];",
            f"      for (int64_t i = 0; i < {nd}; i++) {w.replace('(i)', f'({nx} + i)')} = "
            f"D[lane * {nd} + i];",
            f"      for (int64_t i = 0; i < {nl}; i++) {w.replace('(i)', f'({nx + nd} + i)')} = "
            f"Lh[lane * {nl} + i];",
            "    }", "    int64_t k;", "    for (k = k0; k < k1; k++) {"]
    out += ["  " + c for c in calls]
    out += ["    }",
            "    for (int64_t j = 0; j < n; j++) {", "      const int64_t lane = l0 + j;",
            f"      for (int64_t i = 0; i < {nx}; i++) X[lane * {nx} + i] = {w};",
            f"      for (int64_t i = 0; i < {nd}; i++) D[lane * {nd} + i] = "
            f"{w.replace('(i)', f'({nx} + i)')};",
            f"      for (int64_t i = 0; i < {nl}; i++) Lh[lane * {nl} + i] = "
            f"{w.replace('(i)', f'({nx + nd} + i)')};",
            "    }", "  }", "  free(W);", "  return -1;", "}"]
    return "\n".join(out) + "\n"
