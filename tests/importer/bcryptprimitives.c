/*
 * A stand-in bcryptprimitives.dll for running Rust-built DLLs under Wine 8, which has no
 * bcryptprimitives.dll. Windows 10 and later ship the real one; Rust's standard library
 * imports its ProcessPrng to seed hash maps. This file exists only for the Wine test: it
 * is built next to the test importer (DLLs beside the executable load first) and is never
 * part of an FMU.
 *
 * ProcessPrng fills the buffer from the system's random source, as the real one does, and
 * always returns TRUE (the documented contract).
 */
#include <windows.h>
#include <bcrypt.h>

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T size) {
    while (size > 0) {
        ULONG chunk = size > 0x7fffffffu ? 0x7fffffffu : (ULONG)size;
        if (BCryptGenRandom(NULL, data, chunk, BCRYPT_USE_SYSTEM_PREFERRED_RNG) != 0) {
            /* The real ProcessPrng cannot fail; a seed of zeros is still a seed. */
            ZeroMemory(data, chunk);
        }
        data += chunk;
        size -= chunk;
    }
    return TRUE;
}
