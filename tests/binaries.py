"""What a shipped binary asks of the machine that loads it, read from the file itself
(no objdump): an ELF shared object's needed libraries and symbol versions, a PE DLL's
machine, exports and imports. Written from the ELF-64 and PE/COFF specifications."""

import struct

# ELF section types
SHT_DYNAMIC = 6
SHT_GNU_VERNEED = 0x6FFFFFFE


class Elf:
    """A 64-bit little-endian ELF file."""

    def __init__(self, path):
        self.data = data = open(path, "rb").read()
        assert data[:4] == b"\x7fELF", f"{path} is not an ELF file"
        assert data[4] == 2 and data[5] == 1, f"{path} is not 64-bit little-endian"
        self.machine, = struct.unpack_from("<H", data, 0x12)
        shoff, = struct.unpack_from("<Q", data, 0x28)
        shentsize, shnum = struct.unpack_from("<HH", data, 0x3A)
        # (name, type, flags, addr, offset, size, link, info, addralign, entsize)
        self.sections = [struct.unpack_from("<IIQQQQIIQQ", data, shoff + i * shentsize)
                         for i in range(shnum)]

    def _string(self, table_index, offset):
        start = self.sections[table_index][4] + offset
        return self.data[start:self.data.index(b"\0", start)].decode()

    def needed(self):
        """The DT_NEEDED entries: the libraries the loader must find."""
        dynamic = next(s for s in self.sections if s[1] == SHT_DYNAMIC)
        names = []
        for offset in range(dynamic[4], dynamic[4] + dynamic[5], 16):
            tag, value = struct.unpack_from("<qQ", self.data, offset)
            if tag == 0:
                break
            if tag == 1:  # DT_NEEDED
                names.append(self._string(dynamic[6], value))
        return names

    def version_needs(self):
        """{library: [version, ...]} from the GNU version-needs section (.gnu.version_r):
        the symbol versions the library must provide, e.g. {"libc.so.6": ["GLIBC_2.14"]}."""
        section = next((s for s in self.sections if s[1] == SHT_GNU_VERNEED), None)
        if section is None:
            return {}
        needs = {}
        offset, count, strings = section[4], section[7], section[6]
        for _ in range(count):
            _version, aux_count, file_name, aux, following = struct.unpack_from(
                "<HHIII", self.data, offset)
            versions = []
            aux_offset = offset + aux
            for _ in range(aux_count):
                _hash, _flags, _other, name, aux_next = struct.unpack_from(
                    "<IHHII", self.data, aux_offset)
                versions.append(self._string(strings, name))
                aux_offset += aux_next
            needs[self._string(strings, file_name)] = versions
            if following == 0:
                break
            offset += following
        return needs


def glibc_version(name):
    """(2, 14) for "GLIBC_2.14"; None for another version name."""
    if not name.startswith("GLIBC_"):
        return None
    return tuple(int(part) for part in name[len("GLIBC_"):].split("."))


class Pe:
    """A PE/COFF image (an .exe or .dll)."""

    MACHINE_AMD64 = 0x8664
    PE32_PLUS = 0x20B
    FILE_DLL = 0x2000

    def __init__(self, path):
        self.data = data = open(path, "rb").read()
        assert data[:2] == b"MZ", f"{path} has no DOS header"
        pe, = struct.unpack_from("<I", data, 0x3C)
        assert data[pe:pe + 4] == b"PE\0\0", f"{path} has no PE signature"
        (self.machine, sections, _time, _symbols, _count, optional_size,
         self.characteristics) = struct.unpack_from("<HHIIIHH", data, pe + 4)
        optional = pe + 24
        self.magic, = struct.unpack_from("<H", data, optional)
        # PE32+: NumberOfRvaAndSizes at 108, the data directories from 112.
        directories, = struct.unpack_from("<I", data, optional + 108)
        self.directories = [struct.unpack_from("<II", data, optional + 112 + 8 * i)
                            for i in range(directories)]
        table = optional + optional_size
        # (virtual size, virtual address, raw size, raw pointer)
        self.sections = [struct.unpack_from("<IIII", data, table + 40 * i + 8)
                         for i in range(sections)]

    def _offset(self, rva):
        for size, address, raw_size, raw in self.sections:
            if address <= rva < address + max(size, raw_size):
                return raw + rva - address
        raise ValueError(f"RVA {rva:#x} is in no section")

    def _string(self, rva):
        start = self._offset(rva)
        return self.data[start:self.data.index(b"\0", start)].decode()

    def exports(self):
        """The names the DLL exports."""
        rva, size = self.directories[0]
        if size == 0:
            return []
        at = self._offset(rva)
        names_count, = struct.unpack_from("<I", self.data, at + 24)
        names_rva, = struct.unpack_from("<I", self.data, at + 32)
        names = self._offset(names_rva)
        return [self._string(struct.unpack_from("<I", self.data, names + 4 * i)[0])
                for i in range(names_count)]

    def imports(self):
        """{DLL name: [function name or "#ordinal", ...]} of the import directory."""
        rva, size = self.directories[1]
        result = {}
        if size == 0:
            return result
        at = self._offset(rva)
        while True:
            lookup, _time, _chain, name, first_thunk = struct.unpack_from(
                "<IIIII", self.data, at)
            if name == 0:
                break
            functions = []
            thunk = self._offset(lookup or first_thunk)
            while True:
                entry, = struct.unpack_from("<Q", self.data, thunk)
                if entry == 0:
                    break
                if entry & (1 << 63):
                    functions.append(f"#{entry & 0xFFFF}")
                else:
                    functions.append(self._string((entry & 0x7FFFFFFF) + 2))  # after the hint
                thunk += 8
            result[self._string(name)] = functions
            at += 20
        return result
