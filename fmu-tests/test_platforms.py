"""The binaries of every platform the archives carry work, not only exist
(docs/platforms.md):

- linux64: the `.so` needs glibc 2.17 at most (its versioned symbol references, objdump);
- win64: the `.dll` exports exactly the 34 FMI 2.0 co-simulation functions and imports only
  DLLs that every Windows has (objdump -p); the C importer fmu-tests/c/platform_importer.c,
  cross-compiled with x86_64-w64-mingw32-gcc, runs SeatedHuman and SeatVehicle from it
  under Wine with a file:/// resource URI (10 s at 1 ms of a sine input, a state get/set
  round trip), and its outputs equal those of the same importer built natively on the
  linux64 `.so` within 1e-9 relative;
- darwin64: one universal `.dylib` whose x86_64 and arm64 slices are both Mach-O dynamic
  libraries exporting the 34 functions (llvm-nm), in an archive fmpy accepts.

The tools are Debian's binutils, llvm, gcc-mingw-w64-x86-64 and wine64; `cargo xtask test`
installs them. A missing tool fails with the package to install. Skipped under valgrind
(scripts/memcheck.py): these tests only run other processes.
"""

import os
import re
import shutil
import struct
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT, find_fmu

pytestmark = pytest.mark.skipif(
    bool(os.environ.get("SEATED_HUMAN_UNDER_VALGRIND")), reason="runs only other processes; nothing to trace"
)

MODEL_IDENTIFIERS = sorted(p.stem for p in (ROOT / "modelDescription").glob("*.xml"))
C_SOURCES = Path(__file__).resolve().parent / "c"

# FMI 2.0 section 2.1.2 plus 4.2: the common and the co-simulation functions.
FMI2_FUNCTIONS = sorted(
    "fmi2" + name
    for name in """GetTypesPlatform GetVersion SetDebugLogging Instantiate FreeInstance SetupExperiment
    EnterInitializationMode ExitInitializationMode Terminate Reset GetReal GetInteger GetBoolean GetString
    SetReal SetInteger SetBoolean SetString GetFMUstate SetFMUstate FreeFMUstate SerializedFMUstateSize
    SerializeFMUstate DeSerializeFMUstate GetDirectionalDerivative SetRealInputDerivatives
    GetRealOutputDerivatives DoStep CancelStep GetStatus GetRealStatus GetIntegerStatus GetBooleanStatus
    GetStringStatus""".split()
)
# DLLs present on every Windows (7 and later for the api-ms-win sets Rust std uses; ProcessPrng's
# bcryptprimitives since 8). A MinGW runtime DLL (libgcc_s, libwinpthread) is not among them.
SYSTEM_DLLS = {
    "kernel32.dll", "ntdll.dll", "advapi32.dll", "msvcrt.dll", "userenv.dll", "ws2_32.dll",
    "bcryptprimitives.dll", "api-ms-win-core-synch-l1-2-0.dll", "shell32.dll", "ole32.dll",
}
GLIBC_FLOOR = (2, 17)
# The platforms the archives under test carry: $SEATED_HUMAN_PLATFORMS (comma-separated; set by
# `cargo xtask test`, which packages all three), else all three of `cargo xtask fmu`; an
# archive packaged with `cargo xtask fmu --platforms ...` is checked with the variable set to that list.
PACKAGED = os.environ.get("SEATED_HUMAN_PLATFORMS", "linux64,win64,darwin64").split(",")


def needs(platform):
    if platform not in PACKAGED:
        pytest.skip(f"{platform} is not packaged in this run (SEATED_HUMAN_PLATFORMS={','.join(PACKAGED)}); "
                    "`cargo xtask fmu` without --platforms packages all three")


def tool(*names, package):
    for name in names:
        found = shutil.which(name) or (name if os.path.isfile(name) else None)
        if found:
            return found
    pytest.fail(f"{names[0]} not found: install the Debian package {package} (apt-get install {package})")


def run(cmd, **kwargs):
    result = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=300, **kwargs)
    if result.returncode != 0:
        pytest.fail(f"{' '.join(map(str, cmd))} exited {result.returncode}:\n{result.stdout[-2000:]}\n{result.stderr[-4000:]}")
    return result


@pytest.fixture(scope="module")
def unpacked(tmp_path_factory):
    """Every packaged FMU, unzipped: identifier -> folder."""
    base = tmp_path_factory.mktemp("platforms")
    folders = {}
    for identifier in MODEL_IDENTIFIERS:
        path = find_fmu().with_name(f"{identifier}.fmu")
        if not path.is_file():
            pytest.fail(f"{path} does not exist: build it with `cargo xtask fmu`")
        with zipfile.ZipFile(path) as z:
            z.extractall(base / identifier)
        folders[identifier] = base / identifier
    return folders


def binary(unpacked, identifier, platform, extension):
    path = unpacked[identifier] / "binaries" / platform / f"{identifier}.{extension}"
    assert path.is_file(), f"{identifier}.fmu carries no binaries/{platform}/{path.name}"
    return path


# --- linux64 ---------------------------------------------------------------------------------


def glibc_versions(so):
    dynamic = run([tool("objdump", package="binutils"), "-T", so]).stdout
    return sorted({tuple(map(int, v.split("."))) for v in re.findall(r"GLIBC_(\d+(?:\.\d+)+)", dynamic)})


@pytest.mark.parametrize("identifier", MODEL_IDENTIFIERS)
def test_linux64_needs_glibc_2_17_at_most(unpacked, identifier):
    versions = glibc_versions(binary(unpacked, identifier, "linux64", "so"))
    assert versions, "no versioned glibc symbol found: objdump -T output not understood"
    newest = versions[-1]
    assert newest <= GLIBC_FLOOR, f"{identifier}.so needs GLIBC_{'.'.join(map(str, newest))}; floor is 2.17"


# --- win64 -----------------------------------------------------------------------------------


def pe_exports_and_imports(dll):
    objdump = tool("x86_64-w64-mingw32-objdump", "objdump", package="binutils-mingw-w64-x86-64")
    text = run([objdump, "-p", dll]).stdout
    imports = {name.lower() for name in re.findall(r"^\s*DLL Name: (\S+)", text, re.M)}
    table = text.split("[Ordinal/Name Pointer] Table", 1)
    assert len(table) == 2, "objdump -p shows no export name table"
    exports = re.findall(r"^\s*\[\s*\d+\]\s+(\S+)\s*$", table[1].split("\n\n", 1)[0], re.M)
    return sorted(exports), imports


def test_win64_exports_exactly_the_fmi2_functions_and_imports_system_dlls_only(unpacked):
    needs("win64")
    exports, imports = pe_exports_and_imports(binary(unpacked, "SeatedHuman", "win64", "dll"))
    assert exports == FMI2_FUNCTIONS, f"unexpected: {set(exports) - set(FMI2_FUNCTIONS)}, missing: {set(FMI2_FUNCTIONS) - set(exports)}"
    # the Universal C Runtime's API sets are part of every Windows 10
    beyond = {name for name in imports - SYSTEM_DLLS if not name.startswith("api-ms-win-crt-")}
    assert imports and not beyond, f"imports beyond the system DLLs: {sorted(beyond)}"


def wine_program():
    return tool("wine64", "wine", "/usr/lib/wine/wine64", package="wine64")


@pytest.fixture(scope="module")
def importers(tmp_path_factory):
    """The C importer built natively and for Windows, with the ProcessPrng shim DLL beside the .exe."""
    needs("win64")
    out = tmp_path_factory.mktemp("importers")
    source = C_SOURCES / "platform_importer.c"
    native = out / "platform_importer"
    run([tool("cc", "gcc", package="gcc"), "-O1", "-o", native, source, "-ldl", "-lm"])
    mingw = tool("x86_64-w64-mingw32-gcc", package="gcc-mingw-w64-x86-64")
    windows = out / "platform_importer.exe"
    run([mingw, "-O1", "-o", windows, source])
    run([mingw, "-shared", "-O1", "-o", out / "bcryptprimitives.dll", C_SOURCES / "bcryptprimitives_shim.c", "-ladvapi32"])
    return native, windows


def wine_environment():
    """A Wine prefix kept in the target directory (its first start takes a while), quiet."""
    target = Path(os.environ.get("CARGO_TARGET_DIR") or ROOT / "target")
    prefix = (target if target.is_absolute() else ROOT / target) / "wine-prefix"
    prefix.mkdir(parents=True, exist_ok=True)
    return dict(os.environ, WINEPREFIX=str(prefix), WINEDEBUG="-all", WINEDLLOVERRIDES="mscoree,mshtml=")


def parse_rows(stdout):
    rows = np.array([[float(x) for x in line.split()] for line in stdout.splitlines() if line.strip()])
    assert rows.shape[0] == 1000, f"expected 1000 rows (10 s, every 10 ms), got {rows.shape[0]}"
    return rows


def importer_arguments(unpacked, identifier, windows):
    from fmpy import read_model_description

    folder = unpacked[identifier]
    md = read_model_description(str(folder))
    inputs = {"SeatedHuman": ("seat_az", 1.0, 4.0), "SeatVehicle": ("seat_Fz", 200.0, 2.0)}
    name, amplitude, frequency_hz = inputs[identifier]
    reference = {v.name: v.valueReference for v in md.modelVariables}
    outputs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
    resources = folder / "resources"
    uri = f"file:///Z:{resources.as_posix()}" if windows else resources.as_uri()
    return [md.guid, uri, reference[name], amplitude, frequency_hz, *outputs]


@pytest.mark.parametrize("identifier", ["SeatedHuman", "SeatVehicle"])
def test_win64_under_wine_equals_linux64(unpacked, importers, identifier):
    needs("win64")
    native, windows = importers
    so = binary(unpacked, identifier, "linux64", "so")
    dll = binary(unpacked, identifier, "win64", "dll")
    linux = run([native, so, *importer_arguments(unpacked, identifier, windows=False)])
    wine = run([wine_program(), windows, f"Z:{dll}", *importer_arguments(unpacked, identifier, windows=True)],
               env=wine_environment())
    for result in (linux, wine):
        assert "state round trip: equal" in result.stderr, result.stderr
    on_linux, on_windows = parse_rows(linux.stdout), parse_rows(wine.stdout)
    assert np.all(np.isfinite(on_linux)) and np.any(on_linux[:, 1:] != 0.0)
    scale = np.maximum(np.abs(on_linux), 1e-300)
    worst = np.max(np.abs(on_windows - on_linux) / scale)
    assert worst <= 1e-9, f"{identifier}: win64 under Wine differs from linux64 by {worst:.3g} relative"


# --- darwin64 --------------------------------------------------------------------------------

MACHO_CPU = {0x01000007: "x86_64", 0x0100000C: "arm64"}
MH_DYLIB = 6


def macho_slices(path):
    """(architecture, Mach-O file type) of each slice of a universal (fat) file."""
    data = path.read_bytes()
    magic, count = struct.unpack_from(">II", data, 0)
    assert magic == 0xCAFEBABE, f"{path.name} is not a universal Mach-O file (magic {magic:#x})"
    slices = []
    for i in range(count):
        _, _, offset, _, _ = struct.unpack_from(">iiIII", data, 8 + 20 * i)
        slice_magic, cpu, _, filetype = struct.unpack_from("<IiiI", data, offset)
        assert slice_magic == 0xFEEDFACF, f"slice {i} is not a 64-bit Mach-O file"
        slices.append((MACHO_CPU.get(cpu, hex(cpu)), filetype))
    return sorted(slices)


def test_darwin64_is_universal_with_two_dylib_slices_exporting_the_fmi2_functions(unpacked):
    needs("darwin64")
    dylib = binary(unpacked, "SeatedHuman", "darwin64", "dylib")
    assert macho_slices(dylib) == [("arm64", MH_DYLIB), ("x86_64", MH_DYLIB)]
    llvm_nm = tool("llvm-nm", package="llvm")
    for arch in ("x86_64", "arm64"):
        symbols = run([llvm_nm, "--extern-only", "--defined-only", "--just-symbol-name", f"--arch={arch}", dylib]).stdout
        exported = sorted(s.lstrip("_") for s in symbols.split() if s.startswith("_fmi2"))
        assert exported == FMI2_FUNCTIONS, f"{arch}: {set(FMI2_FUNCTIONS) ^ set(exported)}"


# --- every archive ---------------------------------------------------------------------------


@pytest.mark.parametrize("identifier", MODEL_IDENTIFIERS)
def test_archive_carries_every_platform_and_its_license(unpacked, identifier):
    from fmpy import read_model_description
    from fmpy.validation import validate_fmu

    path = str(find_fmu().with_name(f"{identifier}.fmu"))
    with zipfile.ZipFile(path) as z:
        names = set(z.namelist())
        license_text = z.read("documentation/licenses/LICENSE.txt")
    for platform, extension in (("linux64", "so"), ("win64", "dll"), ("darwin64", "dylib")):
        if platform not in PACKAGED:
            continue
        assert f"binaries/{platform}/{identifier}.{extension}" in names
    assert license_text == (ROOT / "LICENSE").read_bytes()
    md = read_model_description(path)
    assert md.author and md.copyright and md.license.startswith("Apache-2.0"), (md.author, md.copyright, md.license)
    assert validate_fmu(path) == []
