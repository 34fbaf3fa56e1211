/*
 * Test-only bcryptprimitives.dll for wine 8, never shipped in an FMU.
 *
 * Rust's standard library on x86_64-pc-windows-gnu takes its random bytes
 * (HashMap seeds) from bcryptprimitives.dll!ProcessPrng, which every
 * Windows 10 and later has but Debian's wine 8 does not, so its loader
 * refuses the FMU's DLL. This stand-in exports ProcessPrng over
 * BCryptGenRandom (bcrypt.dll, which wine has) and goes into the test's
 * own wine prefix (C:\windows\system32, where Windows keeps the real one).
 */
#include <windows.h>
#include <bcrypt.h>

BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T len) {
    while (len > 0) {
        ULONG n = len > 0x40000000 ? 0x40000000 : (ULONG)len;
        if (BCryptGenRandom(NULL, data, n, BCRYPT_USE_SYSTEM_PREFERRED_RNG) != 0) return FALSE;
        data += n;
        len -= n;
    }
    return TRUE;
}
