/* A stand-in bcryptprimitives.dll for wine 8 only (never shipped): wine 8 has no
 * bcryptprimitives.dll, whose ProcessPrng Rust's standard library imports on
 * Windows (every Windows 10+ system has it). This one fills the buffer from
 * advapi32's RtlGenRandom (SystemFunction036), which wine provides.
 * Built by `cargo xtask test` (platforms stage) next to the harness. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
