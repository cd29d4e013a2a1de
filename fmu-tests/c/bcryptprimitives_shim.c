/* bcryptprimitives.dll for Wine 8 (Debian bookworm), which lacks it: Rust's standard library
 * on Windows imports ProcessPrng from it (present on every Windows since 8). Put next to the
 * importer's .exe for the win64 test only; ProcessPrng fills the buffer from
 * RtlGenRandom (advapi32 SystemFunction036), which Wine has. Never shipped in an FMU. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x40000000u ? 0x40000000u : (ULONG)length;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
