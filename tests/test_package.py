"""The archive: fmpy's validation, its layout, the 44 exported functions and the
libraries the binary needs."""

import ctypes
import os
import struct
import zipfile

from fmpy.validation import validate_fmu

FUNCTIONS = """
fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate
fmi2Reset fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger
fmi2SetBoolean fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate
fmi2SerializedFMUstateSize fmi2SerializeFMUstate fmi2DeSerializeFMUstate
fmi2GetDirectionalDerivative
fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep
fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus fmi2GetStringStatus
fmi2EnterEventMode fmi2NewDiscreteStates fmi2EnterContinuousTimeMode
fmi2CompletedIntegratorStep fmi2SetTime fmi2SetContinuousStates fmi2GetDerivatives
fmi2GetEventIndicators fmi2GetContinuousStates fmi2GetNominalsOfContinuousStates
""".split()


def test_fmpy_validation_reports_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_archive_holds_the_three_entries_at_the_root(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        names = sorted(z.namelist())
        assert names == ["binaries/linux64/HalfCar.so", "documentation/index.html",
                         "modelDescription.xml"]
        page = z.read("documentation/index.html").decode()
        assert "front.tireForce" in page and "OMSimulator" in page


def test_the_library_exports_all_44_functions(unzipped):
    assert len(FUNCTIONS) == 44
    library = ctypes.CDLL(os.path.join(unzipped, "binaries", "linux64", "HalfCar.so"))
    missing = [f for f in FUNCTIONS if not hasattr(library, f)]
    assert missing == []
    library.fmi2GetVersion.restype = ctypes.c_char_p
    library.fmi2GetTypesPlatform.restype = ctypes.c_char_p
    assert library.fmi2GetVersion() == b"2.0"
    assert library.fmi2GetTypesPlatform() == b"default"


def needed_libraries(path):
    """DT_NEEDED entries of a 64-bit little-endian ELF shared object."""
    data = open(path, "rb").read()
    assert data[:4] == b"\x7fELF" and data[4] == 2 and data[5] == 1
    shoff, = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum = struct.unpack_from("<HH", data, 0x3A)
    sections = [struct.unpack_from("<IIQQQQIIQQ", data, shoff + i * shentsize)
                for i in range(shnum)]
    dynamic = next(s for s in sections if s[1] == 6)  # SHT_DYNAMIC
    strtab = sections[dynamic[6]]  # sh_link: the string table
    names = []
    for offset in range(dynamic[4], dynamic[4] + dynamic[5], 16):
        tag, value = struct.unpack_from("<qQ", data, offset)
        if tag == 0:
            break
        if tag == 1:  # DT_NEEDED
            start = strtab[4] + value
            names.append(data[start:data.index(b"\0", start)].decode())
    return names


def test_the_library_links_only_libc_libm_libgcc_and_the_loader(unzipped):
    needed = needed_libraries(os.path.join(unzipped, "binaries", "linux64", "HalfCar.so"))
    assert needed, "no DT_NEEDED entries found"
    allowed = ("libc.so", "libm.so", "libgcc_s.so", "ld-linux")
    assert [n for n in needed if not n.startswith(allowed)] == [], needed


def test_default_experiment_is_one_road_length(md):
    assert float(md.defaultExperiment.startTime) == 0.0
    assert float(md.defaultExperiment.stopTime) == 100.0 / 20.0
