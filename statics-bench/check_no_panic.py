#!/usr/bin/env python3
"""Checks the machine code of the generated functions for panicking branches.

examples/callgrind_probe.rs wraps each generated function in a `#[no_mangle]
#[inline(never)] probe_<case>` (the generated function is inlined into it; the frame
functions take the frame as a run-time argument, so every arm of their `match` is there).
This script disassembles the release build with objdump and lists every function each
generated probe calls or jumps to outside itself, directly or through the GOT. It fails if any
is not in ALLOWED (the libm functions the generated code uses), in particular if any
`core::panicking::*`, `*_failed`, bounds-check or `abort` symbol is reachable. A call into
`statics_runtime::` (the loops of `form = recursive`, the sine and cosine kernel) is followed:
that function's own callees are checked the same way.

    python3 statics-bench/check_no_panic.py
"""

import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
ALLOWED = {"sincos", "sin", "cos", "sqrt", "pow", "powi"}
# What the loops of the recursive form may call besides: the compiler's own copies and fills
# of their small arrays (they cannot panic or allocate).
ALLOWED_IN_RUNTIME = {"memcpy", "memset"}
# std's cached `cpuid` (`is_x86_feature_detected!`, in the kernel's choice of 4 AVX lanes at run
# time): its first call fills the cache, which cannot panic or allocate.
ALLOWED_IN_RUNTIME.add("std_detect::detect::cache::detect_and_initialize")
# Followed like the runtime's functions: the generated code's own functions, where LLVM left
# one out of line in its probe (a lane-typed Jacobian).
FOLLOWED = ("statics_runtime::", "statics_bench::")
# GOT slots of a position-independent binary that `objdump` names `_DYNAMIC+0x…`: slot -> symbol.
GOT = {}


def read_got(binary):
    """Resolves the binary's `R_X86_64_RELATIVE` GOT slots to the symbols they point at."""
    names = {}
    for l in subprocess.run(["nm", "-C", binary], capture_output=True, text=True).stdout.splitlines():
        f = l.split(" ", 2)
        if len(f) == 3 and f[0] and f[1] in "TtBbDd":
            names[int(f[0], 16)] = f[2]
    for l in subprocess.run(["readelf", "-rW", binary], capture_output=True, text=True).stdout.splitlines():
        f = l.split()
        if len(f) >= 4 and f[2] == "R_X86_64_RELATIVE":
            target = int(f[3], 16)
            if target in names:
                GOT[int(f[0], 16)] = names[target]


def symbol(address, name):
    """`name`, or the symbol behind a GOT slot that `objdump` could only name `_DYNAMIC+…`."""
    if name.startswith("_DYNAMIC"):
        return GOT.get(int(address, 16), name)
    return base(name)


def target_dir():
    return os.environ.get("CARGO_TARGET_DIR") or os.path.join(ROOT, "target")


def base(symbol):
    """`sincos@GLIBC_2.2.5` -> `sincos`, `foo+0x12` -> `foo`."""
    return symbol.split("@")[0].split("+")[0]


def jump_table_stays_inside(binary, body, jump_line):
    """Whether `jmp *%reg` is LLVM's switch lowering (`lea table(%rip),%r1; movslq
    (%r1,%idx,4),%r2; add %r1,%r2; jmp *%r2`, bounded by a `cmp $K` / `ja` before it) and
    every one of its K + 1 table entries targets an address inside the function."""
    lines = body.splitlines()
    i = lines.index(jump_line)
    # (The scheduler may put an unrelated instruction or two between the steps, and hoist the
    # table's `lea` out of a loop: it is looked for anywhere before.)
    window = "\n".join(lines[max(0, i - 6):i + 1])
    m = re.search(r"movslq\s+\((%\w+),%\w+,4\),(%\w+)"
                  r"\n(?:.*\n){0,2}.*add\s+\1,\2\n(?:.*\n){0,2}.*jmp\s+\*\2", window)
    if not m:
        return False
    leas = [re.search(r"lea\s+\S+\(%rip\)," + re.escape(m[1]) + r"\s+# ([0-9a-f]+)", l)
            for l in lines[:i]]
    leas = [x for x in leas if x]
    if not leas:
        return False
    table = int(leas[-1][1], 16)
    bound = None
    for l in reversed(lines[:i]):
        c = re.search(r"\bcmp[wlq]?\s+\$0x([0-9a-f]+),", l)
        if c:
            bound = int(c[1], 16)
            break
    if bound is None:
        return False
    addresses = [int(a, 16) for a in re.findall(r"^\s+([0-9a-f]+):", body, re.M)]
    lo, hi = min(addresses), max(addresses)
    dump = subprocess.run(
        ["objdump", "-s", f"--start-address={table:#x}",
         f"--stop-address={table + 4 * (bound + 1):#x}", binary],
        capture_output=True, text=True, check=True,
    ).stdout
    data = bytearray()
    for l in dump.splitlines():
        f = re.match(r"\s*([0-9a-f]+) ((?:[0-9a-f]{2,8} ?){1,4})", l)
        if f and int(f[1], 16) >= table - 16:
            data += bytes.fromhex(f[2].replace(" ", ""))
    entries = [int.from_bytes(data[k:k + 4], "little", signed=True)
               for k in range(0, 4 * (bound + 1), 4)]
    return len(entries) == bound + 1 and all(lo <= table + e <= hi for e in entries)


def callees_of(binary, name, body):
    """The symbols a function calls or jumps to outside itself, the addresses of its direct
    callees, its unresolved indirect calls and its jump tables."""
    callees, reached, indirect_unresolved, tables = set(), set(), 0, 0
    registers = {}
    for line in body.splitlines():
        # A GOT load: mov 0x...(%rip),%reg   # addr <symbol>
        m = re.search(r"mov\s+\S+\(%rip\),(%\w+)\s+# ([0-9a-f]+) <([^>]+)>", line)
        if m:
            registers[m[1]] = symbol(m[2], m[3])
        m = re.search(r"\b(call|jmp)\s+([0-9a-f]+) <([^>]+)>", line)
        if m and base(m[3]) != name:
            callees.add(base(m[3]))
            if "+" not in m[3]:
                reached.add(int(m[2], 16))
        m = re.search(r"\bcall\s+\*\S*\(%rip\)\s+# ([0-9a-f]+) <([^>]+)>", line)
        if m:
            callees.add(symbol(m[1], m[2]))
        m = re.search(r"\b(call|jmp)\s+\*(%\w+)$", line.strip())
        if m:
            if m[2] in registers:
                callees.add(registers[m[2]])
            elif m[1] == "jmp" and jump_table_stays_inside(binary, body, line):
                tables += 1
            else:
                indirect_unresolved += 1
    return callees, reached, indirect_unresolved, tables


def main():
    subprocess.run(
        ["cargo", "build", "--release", "-p", "statics-bench", "--example", "callgrind_probe"],
        cwd=ROOT, check=True,
    )
    probe = os.path.join(target_dir(), "release", "examples", "callgrind_probe")
    read_got(probe)
    listing = subprocess.run([probe], capture_output=True, text=True, check=True).stdout
    generated = [l.split()[0] for l in listing.splitlines()[1:] if l.endswith(" true")]
    asm = subprocess.run(
        ["objdump", "-d", "-C", "--no-show-raw-insn", probe],
        capture_output=True, text=True, check=True,
    ).stdout
    functions, at = {}, {}
    for block in asm.split("\n\n"):
        m = re.search(r"^([0-9a-f]+) <([^>]+)>:", block, re.M)
        if m:
            functions[m[2]] = block
            at[int(m[1], 16)] = (m[2], block)
    failures = 0
    for case in generated:
        name = f"probe_{case}"
        body = functions.get(name)
        if body is None:
            print(f"{name}: not found in the binary")
            failures += 1
            continue
        # The probe, then every statics_runtime function it reaches (by address: the
        # monomorphisations of one generic function share a demangled name).
        callees, indirect_unresolved, tables, instructions, branches = set(), 0, 0, 0, 0
        work, seen = [(name, body)], {name}
        while work:
            fname, fbody = work.pop()
            c, reached, u, t = callees_of(probe, fname, fbody)
            callees |= c
            indirect_unresolved, tables = indirect_unresolved + u, tables + t
            instructions += sum(1 for l in fbody.splitlines() if re.match(r"\s+[0-9a-f]+:\t", l))
            branches += sum(1 for l in fbody.splitlines() if re.search(r"\tj(?!mp)[a-z]+\s", l))
            for address in reached:
                if address in at and at[address][0].startswith(FOLLOWED):
                    key = f"{at[address][0]}@{address:x}"
                    if key not in seen:
                        seen.add(key)
                        work.append(at[address])
        callees = {c for c in callees if not c.startswith(FOLLOWED)}
        allowed = ALLOWED | (ALLOWED_IN_RUNTIME if len(seen) > 1 else set())
        bad = sorted(c for c in callees if c not in allowed)
        verdict = "ok" if not bad and not indirect_unresolved else "FAIL"
        if verdict != "ok":
            failures += 1
        followed = len(seen) - 1
        print(
            f"{name:<30} {verdict}: {instructions} instructions, {branches} conditional "
            f"branches, calls {sorted(callees) or '-'}"
            + (f" (and {followed} runtime or generated function(s), followed)" if followed else "")
            + (f", {tables} jump table(s) within the function (the match on the frame)" if tables else "")
            + (f", unresolved indirect calls {indirect_unresolved}" if indirect_unresolved else "")
            + (f", NOT ALLOWED {bad}" if bad else "")
        )
    if failures:
        sys.exit(f"{failures} generated function(s) can reach something other than libm")
    print("no generated function calls anything but libm (and, inside the runtime functions "
          "it calls, memcpy/memset and std's cached cpuid): no panicking branch")


if __name__ == "__main__":
    main()
