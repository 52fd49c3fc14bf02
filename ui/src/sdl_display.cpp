// The one file that speaks SDL2: window, renderer, textures, text, screenshots, input.

#include <SDL.h>
#include <SDL_image.h>
#include <SDL_ttf.h>

#include <map>
#include <optional>
#include <stdexcept>

#include "rosto/ui/display.hpp"

namespace rosto::ui {

namespace {

constexpr SDL_Color kBackdrop{0xE6, 0xE8, 0xE4, 0xFF};
constexpr SDL_Color kCaptionBand{0x1E, 0x24, 0x33, 0xFF};
constexpr SDL_Color kCaptionText{0xFF, 0xFF, 0xFF, 0xFF};
constexpr SDL_Color kHighlight{0xFF, 0xD2, 0x4A, 0xFF};  // the word being spoken
constexpr SDL_Color kHighlightText{0x1E, 0x24, 0x33, 0xFF};
constexpr SDL_Color kButton{0x1D, 0x5A, 0xA8, 0xFF};
constexpr SDL_Color kButtonText{0xFF, 0xFF, 0xFF, 0xFF};
constexpr SDL_Color kEntry{0xFF, 0xFF, 0xFF, 0xFF};
constexpr SDL_Color kEntryText{0x10, 0x10, 0x10, 0xFF};

[[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error(what + ": " + SDL_GetError());
}

SDL_Rect sdl(const Rect& r) {
    return {r.x, r.y, r.width, r.height};
}

void fill(SDL_Renderer* renderer, const Rect& r, SDL_Color c) {
    SDL_SetRenderDrawColor(renderer, c.r, c.g, c.b, c.a);
    const SDL_Rect rect = sdl(r);
    SDL_RenderFillRect(renderer, &rect);
}

}  // namespace

struct Display::Impl {
    SDL_Window* window = nullptr;
    SDL_Renderer* renderer = nullptr;
    SDL_Texture* target = nullptr;  // every frame is drawn here, then copied to the window
    SDL_Texture* face = nullptr;
    int faceWidth = 0;
    int faceHeight = 0;
    std::optional<unsigned long> faceVersion;  // of the pixels in `face`
    int width = 0;
    int height = 0;
    std::filesystem::path fontFile;
    mutable std::map<int, TTF_Font*> fonts;

    TTF_Font* font(int px) const {
        auto& f = fonts[px];
        if (f == nullptr) {
            f = TTF_OpenFont(fontFile.c_str(), px);
            if (f == nullptr) {
                fail("cannot open the font " + fontFile.string());
            }
        }
        return f;
    }

    // `text` at (x, y) in `colour`; returns its width.
    int drawText(const std::string& text, int px, int x, int y, SDL_Color colour) const {
        if (text.empty()) {
            return 0;
        }
        SDL_Surface* surface = TTF_RenderUTF8_Blended(font(px), text.c_str(), colour);
        if (surface == nullptr) {
            return 0;
        }
        SDL_Texture* texture = SDL_CreateTextureFromSurface(renderer, surface);
        const SDL_Rect to{x, y, surface->w, surface->h};
        SDL_RenderCopy(renderer, texture, nullptr, &to);
        const int w = surface->w;
        SDL_DestroyTexture(texture);
        SDL_FreeSurface(surface);
        return w;
    }

    // `text` in lines no wider than `most` pixels, broken at spaces.
    std::vector<std::string> wrap(const std::string& text, int px, int most) const {
        std::vector<std::string> lines;
        std::string line;
        size_t i = 0;
        while (i <= text.size()) {
            const size_t end = std::min(text.find(' ', i), text.size());
            const std::string word = text.substr(i, end - i);
            const std::string longer = line.empty() ? word : line + " " + word;
            if (!line.empty() && measure(longer, px) > most) {
                lines.push_back(line);
                line = word;
            } else {
                line = longer;
            }
            i = end + 1;
        }
        if (!line.empty()) {
            lines.push_back(line);
        }
        return lines;
    }

    int measure(const std::string& text, int px) const {
        int w = 0;
        int h = 0;
        TTF_SizeUTF8(font(px), text.c_str(), &w, &h);
        return w;
    }

    // The caption laid out word by word, wrapped to the band; the highlighted word on a band of
    // its own colour. Lines that do not fit scroll: the highlighted word's line stays in view.
    void drawCaption(const Frame& f) const {
        fill(renderer, f.captionRect, kCaptionBand);
        const int px = f.captionFontPx;
        const int lineHeight = TTF_FontLineSkip(font(px));
        const int pad = px / 2;
        const int space = measure(" ", px);
        struct Word {
            size_t offset;
            std::string text;
            int x, line, w;
        };
        std::vector<Word> words;
        int x = 0;
        int line = 0;
        const int available = f.captionRect.width - 2 * pad;
        for (size_t i = 0; i < f.caption.size();) {
            const size_t end = std::min(f.caption.find(' ', i), f.caption.size());
            const std::string word = f.caption.substr(i, end - i);
            const int w = measure(word, px);
            if (x > 0 && x + w > available) {
                x = 0;
                ++line;
            }
            words.push_back({i, word, x, line, w});
            x += w + space;
            i = end + 1;
        }
        const int visibleLines = std::max(1, (f.captionRect.height - pad) / lineHeight);
        int highlightedLine = 0;
        for (const auto& w : words) {
            if (f.highlightLength > 0 && w.offset <= f.highlightOffset &&
                f.highlightOffset < w.offset + w.text.size() + 1) {
                highlightedLine = w.line;
            }
        }
        const int firstLine = std::max(0, highlightedLine - visibleLines + 1);
        for (const auto& w : words) {
            if (w.line < firstLine || w.line >= firstLine + visibleLines) {
                continue;
            }
            const int wx = f.captionRect.x + pad + w.x;
            const int wy = f.captionRect.y + pad / 2 + (w.line - firstLine) * lineHeight;
            const bool lit = f.highlightLength > 0 &&
                             w.offset < f.highlightOffset + f.highlightLength &&
                             f.highlightOffset < w.offset + w.text.size();
            if (lit) {
                fill(renderer, {wx - 4, wy, w.w + 8, lineHeight}, kHighlight);
            }
            drawText(w.text, px, wx, wy, lit ? kHighlightText : kCaptionText);
        }
    }
};

Display::Display(const Options& options) : impl_(std::make_unique<Impl>()) {
    try {
        open(options);
    } catch (...) {
        close();  // SDL and SDL_ttf are left as they were found, so a retry starts clean
        throw;
    }
}

void Display::open(const Options& options) {
    SDL_SetHint(SDL_HINT_VIDEO_ALLOW_SCREENSAVER, "0");
    SDL_SetHint(SDL_HINT_VIDEO_MINIMIZE_ON_FOCUS_LOSS, "0");
    if (SDL_InitSubSystem(SDL_INIT_VIDEO | SDL_INIT_EVENTS) != 0) {
        throw std::runtime_error(
            std::string("no display: SDL could not start its video (") + SDL_GetError() +
            "). Where there is no screen, run the kiosk offscreen (SDL_VIDEODRIVER=offscreen "
            "rosto kiosk ...) or under a virtual X server (xvfb-run -a rosto kiosk ...)");
    }
    if (TTF_Init() != 0) {
        fail("SDL_ttf could not start");
    }
    impl_->fontFile = options.font;
    const bool fullScreen = options.width <= 0 || options.height <= 0;
    impl_->window =
        SDL_CreateWindow(options.title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                         fullScreen ? 1024 : options.width, fullScreen ? 768 : options.height,
                         fullScreen ? SDL_WINDOW_FULLSCREEN_DESKTOP : 0);
    if (impl_->window == nullptr) {
        throw std::runtime_error(
            std::string("no display: SDL could not open a window (") + SDL_GetError() +
            "). Where there is no screen, run the kiosk offscreen (SDL_VIDEODRIVER=offscreen) or "
            "under xvfb-run");
    }
    impl_->renderer = SDL_CreateRenderer(
        impl_->window, -1,
        SDL_RENDERER_ACCELERATED | SDL_RENDERER_PRESENTVSYNC | SDL_RENDERER_TARGETTEXTURE);
    if (impl_->renderer == nullptr) {
        impl_->renderer = SDL_CreateRenderer(impl_->window, -1,
                                             SDL_RENDERER_SOFTWARE | SDL_RENDERER_TARGETTEXTURE);
    }
    if (impl_->renderer == nullptr) {
        fail("SDL could not create a renderer");
    }
    SDL_GetRendererOutputSize(impl_->renderer, &impl_->width, &impl_->height);
    impl_->target = SDL_CreateTexture(impl_->renderer, SDL_PIXELFORMAT_ABGR8888,
                                      SDL_TEXTUREACCESS_TARGET, impl_->width, impl_->height);
    if (impl_->target == nullptr) {
        fail("SDL could not create the screen's texture");
    }
    SDL_ShowCursor(SDL_DISABLE);
}

Display::~Display() {
    close();
}

void Display::close() {
    for (auto& [_, f] : impl_->fonts) {
        TTF_CloseFont(f);
    }
    if (impl_->face != nullptr) {
        SDL_DestroyTexture(impl_->face);
    }
    if (impl_->target != nullptr) {
        SDL_DestroyTexture(impl_->target);
    }
    if (impl_->renderer != nullptr) {
        SDL_DestroyRenderer(impl_->renderer);
    }
    if (impl_->window != nullptr) {
        SDL_DestroyWindow(impl_->window);
    }
    impl_->fonts.clear();
    impl_->face = impl_->target = nullptr;
    impl_->renderer = nullptr;
    impl_->window = nullptr;
    TTF_Quit();
    SDL_QuitSubSystem(SDL_INIT_VIDEO | SDL_INIT_EVENTS);
}

Screen Display::screen() const {
    Screen s;
    s.width = impl_->width;
    s.height = impl_->height;
    float ddpi = 0;
    if (SDL_GetDisplayDPI(SDL_GetWindowDisplayIndex(impl_->window), &ddpi, nullptr, nullptr) == 0 &&
        ddpi > 30 && ddpi < 1000) {
        s.pixelsPerMm = ddpi / 25.4;
    }
    return s;
}

int Display::textWidth(const std::string& text, int fontPx) const {
    return impl_->measure(text, fontPx);
}

// A label too long for one line takes two, broken at a space, never smaller type; the side key
// stands before it.
std::vector<std::string> Display::labelLines(const ButtonView& b, int fontPx) const {
    int room = b.rect.width - fontPx;
    if (!b.sideKey.empty()) {
        room -= impl_->measure(b.sideKey, fontPx * 3 / 4) + fontPx / 2;
    }
    return impl_->wrap(b.label, fontPx, room);
}

void Display::show(const Frame& f) {
    SDL_Renderer* r = impl_->renderer;
    SDL_SetRenderTarget(r, impl_->target);
    fill(r, {0, 0, impl_->width, impl_->height}, kBackdrop);
    if (f.face != nullptr && f.face->width > 0) {
        if (impl_->face == nullptr || impl_->faceWidth != f.face->width ||
            impl_->faceHeight != f.face->height) {
            if (impl_->face != nullptr) {
                SDL_DestroyTexture(impl_->face);
            }
            impl_->face =
                SDL_CreateTexture(r, SDL_PIXELFORMAT_ABGR8888, SDL_TEXTUREACCESS_STREAMING,
                                  f.face->width, f.face->height);
            impl_->faceWidth = f.face->width;
            impl_->faceHeight = f.face->height;
            impl_->faceVersion.reset();
        }
        if (impl_->faceVersion != f.faceVersion) {
            SDL_UpdateTexture(impl_->face, nullptr, f.face->pixels.data(), f.face->width * 4);
            impl_->faceVersion = f.faceVersion;
        }
        const SDL_Rect from = sdl(f.faceSource);
        const SDL_Rect to = sdl(f.faceRect);
        SDL_RenderCopy(r, impl_->face, &from, &to);
    }
    impl_->drawCaption(f);
    for (const auto& b : f.buttons) {
        fill(r, b.rect, kButton);
        const int px = f.textFontPx;
        const int lineH = TTF_FontLineSkip(impl_->font(px));
        int x = b.rect.x + px / 2;
        if (!b.sideKey.empty()) {
            const int keyY = b.rect.y + (b.rect.height - TTF_FontHeight(impl_->font(px))) / 2;
            x += impl_->drawText(b.sideKey, px * 3 / 4, x, keyY + px / 8, kHighlight) + px / 2;
        }
        const auto lines = labelLines(b, px);
        int y = b.rect.y + (b.rect.height - static_cast<int>(lines.size()) * lineH) / 2;
        const SDL_Rect clip = sdl(b.rect);
        SDL_RenderSetClipRect(r, &clip);
        for (const auto& line : lines) {
            impl_->drawText(line, px, x, y, kButtonText);
            y += lineH;
        }
        SDL_RenderSetClipRect(r, nullptr);
    }
    if (f.entry) {
        fill(r, f.entryRect, kEntry);
        const int px = f.textFontPx;
        const int textH = TTF_FontHeight(impl_->font(px));
        impl_->drawText(*f.entry, px, f.entryRect.x + px / 2,
                        f.entryRect.y + (f.entryRect.height - textH) / 2, kEntryText);
    }
    SDL_SetRenderTarget(r, nullptr);
    SDL_RenderCopy(r, impl_->target, nullptr, nullptr);
    SDL_RenderPresent(r);
}

void Display::saveScreenshot(const std::filesystem::path& file) const {
    SDL_Renderer* r = impl_->renderer;
    SDL_Surface* surface = SDL_CreateRGBSurfaceWithFormat(0, impl_->width, impl_->height, 32,
                                                          SDL_PIXELFORMAT_ABGR8888);
    if (surface == nullptr) {
        fail("cannot make the screenshot");
    }
    SDL_SetRenderTarget(r, impl_->target);
    const int read =
        SDL_RenderReadPixels(r, nullptr, SDL_PIXELFORMAT_ABGR8888, surface->pixels, surface->pitch);
    SDL_SetRenderTarget(r, nullptr);
    const std::string partial = file.string() + ".partial.png";
    const bool saved = read == 0 && IMG_SavePNG(surface, partial.c_str()) == 0;
    SDL_FreeSurface(surface);
    std::error_code ec;
    if (!saved) {
        std::filesystem::remove(partial, ec);
        fail("cannot write the screenshot " + file.string());
    }
    std::filesystem::rename(partial, file, ec);
    if (ec) {
        throw std::runtime_error("cannot write the screenshot " + file.string() + ": " +
                                 ec.message());
    }
}

std::vector<InputEvent> Display::poll() {
    std::vector<InputEvent> events;
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
        if (e.type == SDL_QUIT) {
            events.push_back({InputEvent::Kind::Quit, "", 0, 0});
        } else if (e.type == SDL_FINGERDOWN) {
            events.push_back({InputEvent::Kind::Touch, "",
                              static_cast<int>(e.tfinger.x * static_cast<float>(impl_->width)),
                              static_cast<int>(e.tfinger.y * static_cast<float>(impl_->height))});
        } else if (e.type == SDL_MOUSEBUTTONDOWN && e.button.which != SDL_TOUCH_MOUSEID) {
            events.push_back({InputEvent::Kind::Touch, "", e.button.x, e.button.y});
        } else if (e.type == SDL_KEYDOWN) {
            const SDL_Keycode k = e.key.keysym.sym;
            std::string key;
            if (k >= SDLK_0 && k <= SDLK_9) {
                key = std::string(1, static_cast<char>('0' + (k - SDLK_0)));
            } else if (k >= SDLK_KP_1 && k <= SDLK_KP_9) {
                key = std::string(1, static_cast<char>('1' + (k - SDLK_KP_1)));
            } else if (k == SDLK_KP_0) {
                key = "0";
            } else if (k >= SDLK_F1 && k <= SDLK_F8) {
                key = "F" + std::to_string(k - SDLK_F1 + 1);
            } else if (k == SDLK_RETURN || k == SDLK_KP_ENTER) {
                key = "Enter";
            } else if (k == SDLK_BACKSPACE) {
                key = "Backspace";
            } else if (k == SDLK_ESCAPE) {
                key = "Escape";
            }
            if (!key.empty()) {
                events.push_back({InputEvent::Kind::Key, key, 0, 0});
            }
        }
    }
    return events;
}

void Display::simulateKey(const std::string& key) {
    SDL_Keycode k = SDLK_UNKNOWN;
    if (key.size() == 1 && key[0] >= '0' && key[0] <= '9') {
        k = SDLK_0 + (key[0] - '0');
    } else if (key.size() == 2 && key[0] == 'F' && key[1] >= '1' && key[1] <= '8') {
        k = SDLK_F1 + (key[1] - '1');
    } else if (key == "Enter") {
        k = SDLK_RETURN;
    } else if (key == "Backspace") {
        k = SDLK_BACKSPACE;
    } else if (key == "Escape") {
        k = SDLK_ESCAPE;
    } else {
        throw std::invalid_argument("simulateKey: no key '" + key + "'");
    }
    SDL_Event e{};
    e.type = SDL_KEYDOWN;
    e.key.keysym.sym = k;
    e.key.state = SDL_PRESSED;
    SDL_PushEvent(&e);
}

void Display::simulateTouch(double x, double y) {
    SDL_Event e{};
    e.type = SDL_FINGERDOWN;
    e.tfinger.x = static_cast<float>(x);
    e.tfinger.y = static_cast<float>(y);
    e.tfinger.pressure = 1;
    SDL_PushEvent(&e);
}

}  // namespace rosto::ui
