/* Preloaded into the sanitizer runs (tools/sanitize.sh): dlclose does nothing. SDL's offscreen
 * video driver loads Mesa's EGL and llvmpipe with dlopen and unloads them at SDL_Quit; what
 * their globals still held then looks leaked to LeakSanitizer, with no module left to name, so
 * no suppression can match it. Kept loaded, those blocks stay reachable from their globals and
 * a leak of our own still shows. */
int dlclose(void* handle) {
    (void)handle;
    return 0;
}
