// The display: window, renderer, textures, text, screenshots, input. With sdl_support.hpp (the
// handles and colours) and sdl_keys.cpp (the keys), the only code that speaks SDL2.

#include <SDL.h>
#include <SDL_image.h>
#include <SDL_ttf.h>

#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "rosto/core/utf8.hpp"
#include "rosto/ui/display.hpp"
#include "rosto/ui/palette.hpp"
#include "sdl_keys.hpp"
#include "sdl_support.hpp"

namespace rosto::ui {

using namespace sdl_support;

struct Display::Impl {
    // Declared in the order they are made: freed in the reverse one.
    Libraries libraries;
    Window windowHandle;
    Renderer rendererHandle;
    SDL_Window* window = nullptr;      // windowHandle's
    SDL_Renderer* renderer = nullptr;  // rendererHandle's
    Texture target;                    // every frame is drawn here, then copied to the window
    // The face and its layers, each uploaded only when its version changes; the mouth is a
    // streaming texture of the mouth crop's size, the face and the eyes static ones.
    struct Picture {
        Texture texture;
        int width = 0;
        int height = 0;
        std::optional<unsigned long> version;
    };
    Picture face, mouth, eyes, movedFace, logo;
    bool cursorShown = false;
    bool lockedDown = false;
    Uint32 cursorMovedAt = 0;
    int width = 0;
    int height = 0;
    std::filesystem::path fontFile;
    mutable std::map<int, Font> fonts;

    // `picture` holding `image` (version `version`), made or refreshed as needed.
    SDL_Texture* upload(Picture& picture, const synth::RgbaImage& image, unsigned long version,
                        bool streaming, bool blended) {
        if (picture.texture == nullptr || picture.width != image.width ||
            picture.height != image.height) {
            picture.texture.reset(SDL_CreateTexture(
                renderer, SDL_PIXELFORMAT_ABGR8888,
                streaming ? SDL_TEXTUREACCESS_STREAMING : SDL_TEXTUREACCESS_STATIC, image.width,
                image.height));
            if (picture.texture == nullptr) {
                fail("SDL could not make a texture for the face");
            }
            SDL_SetTextureBlendMode(picture.texture.get(),
                                    blended ? SDL_BLENDMODE_BLEND : SDL_BLENDMODE_NONE);
            picture.width = image.width;
            picture.height = image.height;
            picture.version.reset();
        }
        SDL_Texture* texture = picture.texture.get();
        if (picture.version == version) {
            return texture;
        }
        const size_t row = static_cast<size_t>(image.width) * 4;
        void* pixels = nullptr;
        int pitch = 0;
        if (streaming && SDL_LockTexture(texture, nullptr, &pixels, &pitch) == 0) {
            for (int y = 0; y < image.height; ++y) {
                std::memcpy(static_cast<uint8_t*>(pixels) + static_cast<size_t>(y) * pitch,
                            image.at(0, y), row);
            }
            SDL_UnlockTexture(texture);
        } else {
            SDL_UpdateTexture(texture, nullptr, image.pixels.data(), image.width * 4);
        }
        picture.version = version;
        return texture;
    }

    // Draws the part of `texture` (w × h, at face pixels x, y) that lies in the shown part of
    // the face, where the frame puts it (scaled, and zoomed for breathing).
    void drawOnFace(const Frame& f, SDL_Texture* texture, int x, int y, int w, int h) const {
        const Rect& s = f.faceSource;
        const int x0 = std::max(x, s.x);
        const int y0 = std::max(y, s.y);
        const int x1 = std::min(x + w, s.right());
        const int y1 = std::min(y + h, s.bottom());
        if (x1 <= x0 || y1 <= y0 || s.width <= 0 || s.height <= 0) {
            return;
        }
        const double scale = static_cast<double>(f.faceRect.width) / s.width;
        const double zoom = std::max(1.0, f.faceZoom);
        const double cx = f.faceRect.x + f.faceRect.width / 2.0;
        const double by = f.faceRect.bottom();
        const auto screenX = [&](int fx) {
            return cx + (f.faceRect.x + (fx - s.x) * scale - cx) * zoom;
        };
        const auto screenY = [&](int fy) {
            return by + (f.faceRect.y + (fy - s.y) * scale - by) * zoom;
        };
        const SDL_Rect from{x0 - x, y0 - y, x1 - x0, y1 - y0};
        const SDL_FRect to{static_cast<float>(screenX(x0)), static_cast<float>(screenY(y0)),
                           static_cast<float>(screenX(x1) - screenX(x0)),
                           static_cast<float>(screenY(y1) - screenY(y0))};
        SDL_RenderCopyF(renderer, texture, &from, &to);
    }

    TTF_Font* font(int px) const {
        Font& f = fonts[px];
        if (f == nullptr) {
            f.reset(TTF_OpenFont(fontFile.c_str(), px));
            if (f == nullptr) {
                fail("cannot open the font " + fontFile.string());
            }
        }
        return f.get();
    }

    // `text` at (x, y) in `colour`; returns its width.
    int drawText(const std::string& text, int px, int x, int y, SDL_Color colour) const {
        if (text.empty()) {
            return 0;
        }
        const Surface surface(TTF_RenderUTF8_Blended(font(px), text.c_str(), colour));
        if (surface == nullptr) {
            return 0;
        }
        const Texture texture(SDL_CreateTextureFromSurface(renderer, surface.get()));
        const SDL_Rect to{x, y, surface->w, surface->h};
        SDL_RenderCopy(renderer, texture.get(), nullptr, &to);
        return surface->w;
    }

    // A word of a text laid out in lines no wider than `most` pixels, broken at spaces.
    struct Word {
        size_t offset;  // bytes into the text
        std::string text;
        int x, line, width;
    };

    // The one text wrapper: captions draw its words where it puts them, button labels join
    // them into their lines.
    std::vector<Word> layOutWords(const std::string& text, int px, int most) const {
        const int space = measure(" ", px);
        std::vector<Word> words;
        int x = 0;
        int line = 0;
        for (size_t i = 0; i < text.size();) {
            const size_t end = std::min(text.find(' ', i), text.size());
            const std::string word = text.substr(i, end - i);
            const int w = measure(word, px);
            if (x > 0 && x + w > most) {
                x = 0;
                ++line;
                // a currency sign goes down with its amount: "R$" never ends a line
                if (!words.empty() && words.back().text == "R$" && words.back().x > 0) {
                    words.back().line = line;
                    words.back().x = 0;
                    x = words.back().width + space;
                }
            }
            words.push_back({i, word, x, line, w});
            x += w + space;
            i = end + 1;
        }
        return words;
    }

    std::vector<std::string> wrap(const std::string& text, int px, int most) const {
        std::vector<std::string> lines;
        for (const Word& w : layOutWords(text, px, most)) {
            if (static_cast<size_t>(w.line) >= lines.size()) {
                lines.push_back(w.text);
            } else {
                lines.back() += " " + w.text;
            }
        }
        return lines;
    }

    int measure(const std::string& text, int px) const {
        int w = 0;
        int h = 0;
        TTF_SizeUTF8(font(px), text.c_str(), &w, &h);
        return w;
    }

    // The service's logo and name on the brand's colour along the top.
    void drawHeader(const Frame& f) {
        if (f.headerRect.empty()) {
            return;
        }
        fill(renderer, f.headerRect, sdl(f.theme.button));
        const int pad = f.headerRect.height / 8;
        int x = f.headerRect.x + 2 * pad;
        if (f.logo != nullptr && f.logo->width > 0 && f.logo->height > 0) {
            SDL_Texture* t = upload(logo, *f.logo, f.logoVersion, false, true);
            const int h = f.headerRect.height - 2 * pad;
            const int w = std::min(f.headerRect.width / 4, f.logo->width * h / f.logo->height);
            const SDL_Rect to{x, f.headerRect.y + pad, w, h};
            SDL_RenderCopy(renderer, t, nullptr, &to);
            x += w + 2 * pad;
        }
        const int px = f.textFontPx;
        drawText(f.header, px, x,
                 f.headerRect.y + (f.headerRect.height - TTF_FontHeight(font(px))) / 2,
                 kButtonText);
    }

    // The badge before an option's label: its key, in a yellow square.
    int badgeWidth(const ButtonView& b, int px) const {
        return std::max(px * 3 / 2, measure(b.badge, px) + px / 2);
    }

    // A button or a key: its colours by its style and state, its badge, its label (centred on a
    // key, after the badge on an option).
    void drawButton(const ButtonView& b, const std::vector<std::string>& lines, int px,
                    const Theme& theme) const {
        const auto [paper, ink] = coloursOf(b, theme);
        fill(renderer, b.rect, paper);
        if (b.style == ButtonStyle::Key || !b.enabled) {
            frame(renderer, b.rect, kKeyEdge);
        }
        const bool centred = b.style != ButtonStyle::Option;
        const int lineH = TTF_FontLineSkip(font(px));
        int x = b.rect.x + px / 2;
        if (!b.badge.empty()) {
            const int side = badgeWidth(b, px);
            const Rect badge{x, b.rect.y + (b.rect.height - px * 3 / 2) / 2, side, px * 3 / 2};
            fill(renderer, badge, sdl(theme.highlight));
            const int w = measure(b.badge, px);
            drawText(b.badge, px, badge.x + (side - w) / 2,
                     badge.y + (badge.height - TTF_FontHeight(font(px))) / 2, kHighlightText);
            x += side + px / 2;
        }
        int y = b.rect.y + (b.rect.height - static_cast<int>(lines.size()) * lineH) / 2;
        const SDL_Rect clip = sdl(b.rect);
        SDL_RenderSetClipRect(renderer, &clip);
        for (const auto& line : lines) {
            const int lx = centred ? b.rect.x + (b.rect.width - measure(line, px)) / 2 : x;
            drawText(line, px, lx, y, ink);
            y += lineH;
        }
        SDL_RenderSetClipRect(renderer, nullptr);
    }

    static std::pair<SDL_Color, SDL_Color> coloursOf(const ButtonView& b, const Theme& theme) {
        if (!b.enabled) {
            return {kDisabled, kDisabledText};
        }
        if (b.pressed) {
            return {kPressed, kPressedText};
        }
        switch (b.style) {
            case ButtonStyle::Key:
                return {kKey, kKeyText};
            case ButtonStyle::Correct:
                return {kCorrect, kCorrectText};
            case ButtonStyle::Cancel:
                return {kCancel, kCancelText};
            case ButtonStyle::Confirm:
                return {kConfirm, kConfirmText};
            case ButtonStyle::Option:
            case ButtonStyle::Utility:
                break;
        }
        return {sdl(theme.button), kButtonText};
    }

    // The caption laid out word by word, wrapped to the band; the highlighted word on a band of
    // its own colour. Lines that do not fit scroll: the focus's line stays in view.
    void drawCaption(const Frame& f) const {
        fill(renderer, f.captionRect, kCaptionBand);
        const int px = f.captionFontPx;
        const int lineHeight = TTF_FontLineSkip(font(px));
        const int pad = px / 2;
        const std::vector<Word> words = layOutWords(f.caption, px, f.captionRect.width - 2 * pad);
        // lines start pad / 2 below the band's top
        const int visibleLines = std::max(1, (f.captionRect.height - pad / 2) / lineHeight);
        int focusLine = 0;
        for (const auto& w : words) {
            if (w.offset <= f.captionFocus) {
                focusLine = w.line;
            }
        }
        const int firstLine = std::max(0, focusLine - visibleLines + 1);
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
                fill(renderer, {wx - 4, wy, w.width + 8, lineHeight}, sdl(f.theme.highlight));
            }
            drawText(w.text, px, wx, wy, lit ? kHighlightText : kCaptionText);
        }
    }
};

// A failure half-way frees what was made, and SDL is left as it was found (Impl's members).
Display::Display(const Options& options) : impl_(std::make_unique<Impl>()) {
    open(options);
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
    impl_->libraries.video = true;
    if (TTF_Init() != 0) {
        fail("SDL_ttf could not start");
    }
    impl_->libraries.ttf = true;
    impl_->fontFile = options.font;
    const bool fullScreen = options.width <= 0 || options.height <= 0;
    impl_->windowHandle.reset(
        SDL_CreateWindow(options.title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                         fullScreen ? 1024 : options.width, fullScreen ? 768 : options.height,
                         fullScreen ? SDL_WINDOW_FULLSCREEN_DESKTOP : 0));
    impl_->window = impl_->windowHandle.get();
    if (impl_->window == nullptr) {
        throw std::runtime_error(
            std::string("no display: SDL could not open a window (") + SDL_GetError() +
            "). Where there is no screen, run the kiosk offscreen (SDL_VIDEODRIVER=offscreen) or "
            "under xvfb-run");
    }
    impl_->rendererHandle.reset(SDL_CreateRenderer(
        impl_->window, -1,
        SDL_RENDERER_ACCELERATED | SDL_RENDERER_PRESENTVSYNC | SDL_RENDERER_TARGETTEXTURE));
    if (impl_->rendererHandle == nullptr) {
        impl_->rendererHandle.reset(SDL_CreateRenderer(
            impl_->window, -1, SDL_RENDERER_SOFTWARE | SDL_RENDERER_TARGETTEXTURE));
    }
    impl_->renderer = impl_->rendererHandle.get();
    if (impl_->renderer == nullptr) {
        fail("SDL could not create a renderer");
    }
    SDL_GetRendererOutputSize(impl_->renderer, &impl_->width, &impl_->height);
    impl_->target.reset(SDL_CreateTexture(impl_->renderer, SDL_PIXELFORMAT_ABGR8888,
                                          SDL_TEXTUREACCESS_TARGET, impl_->width, impl_->height));
    if (impl_->target == nullptr) {
        fail("SDL could not create the screen's texture");
    }
    SDL_ShowCursor(SDL_DISABLE);
    impl_->lockedDown = options.lockedDown;
    if (options.lockedDown) {
        SDL_SetHint(SDL_HINT_GRAB_KEYBOARD, "1");
        SDL_SetWindowKeyboardGrab(impl_->window, SDL_TRUE);
    }
}

Display::~Display() = default;

Screen Display::screen() const {
    Screen s;
    s.width = impl_->width;
    s.height = impl_->height;
    return s;  // the density a display reports is often wrong; the operator's kiosk.conf says
}

double Display::refreshHz() const {
    SDL_DisplayMode mode;
    if (SDL_GetWindowDisplayMode(impl_->window, &mode) != 0) {
        return 0;
    }
    return mode.refresh_rate;
}

bool Display::fontHas(const std::string& text) const {
    TTF_Font* f = impl_->font(24);
    for (size_t i = 0; i < text.size();) {
        const int32_t c = core::utf8::decodeOne(text, i);
        if (c < 0 || TTF_GlyphIsProvided32(f, static_cast<Uint32>(c)) == 0) {
            return false;
        }
    }
    return true;
}

int Display::textWidth(const std::string& text, int fontPx) const {
    return impl_->measure(text, fontPx);
}

// A label too long for one line takes two, broken at a space, never smaller type; the side key
// stands before it.
std::vector<std::string> Display::labelLines(const ButtonView& b, int fontPx) const {
    int room = b.rect.width - fontPx;
    if (!b.badge.empty()) {
        room -= impl_->badgeWidth(b, fontPx) + fontPx / 2;
    }
    return impl_->wrap(b.label, fontPx, room);
}

void Display::show(const Frame& f) {
    SDL_Renderer* r = impl_->renderer;
    SDL_SetRenderTarget(r, impl_->target.get());
    if (f.curtain) {  // nothing of the session on the glass, one line to say why
        fill(r, {0, 0, impl_->width, impl_->height}, kCurtain);
        const int px = f.textFontPx;
        const int w = impl_->measure(*f.curtain, px);
        impl_->drawText(*f.curtain, px, (impl_->width - w) / 2, impl_->height / 2 - px,
                        kCurtainText);
    } else {
        drawFrame(f);
    }
    SDL_SetRenderTarget(r, nullptr);
    SDL_RenderCopy(r, impl_->target.get(), nullptr, nullptr);
    SDL_RenderPresent(r);
}

void Display::drawFrame(const Frame& f) {
    SDL_Renderer* r = impl_->renderer;
    fill(r, {0, 0, impl_->width, impl_->height}, sdl(f.theme.backdrop));
    impl_->drawHeader(f);
    if (f.face != nullptr && f.face->width > 0) {
        const SDL_Rect clip = sdl(f.faceRect);  // breathing never draws outside the face's place
        SDL_RenderSetClipRect(r, &clip);
        if (f.movedFace != nullptr) {  // composited, expressed and moved: one picture
            impl_->drawOnFace(
                f, impl_->upload(impl_->movedFace, *f.movedFace, f.movedFaceVersion, true, false),
                0, 0, f.movedFace->width, f.movedFace->height);
        } else {
            impl_->drawOnFace(f, impl_->upload(impl_->face, *f.face, f.faceVersion, false, false),
                              0, 0, f.face->width, f.face->height);
            for (const auto& [layer, picture, streaming] :
                 {std::tuple{&f.eyes, &impl_->eyes, false},
                  std::tuple{&f.mouth, &impl_->mouth, true}}) {
                if (layer->image != nullptr && layer->image->width > 0) {
                    SDL_Texture* t =
                        impl_->upload(*picture, *layer->image, layer->version, streaming, true);
                    impl_->drawOnFace(f, t, layer->x, layer->y, layer->image->width,
                                      layer->image->height);
                }
            }
        }
        SDL_RenderSetClipRect(r, nullptr);
    }
    impl_->drawCaption(f);
    for (const auto& b : f.buttons) {
        impl_->drawButton(b, labelLines(b, f.textFontPx), f.textFontPx, f.theme);
    }
    if (f.entry) {
        fill(r, f.entryRect, kEntry);
        frame(r, f.entryRect, kKeyEdge);
        const int px = f.textFontPx;
        const int textH = TTF_FontHeight(impl_->font(px));
        const int y = f.entryRect.y + (f.entryRect.height - textH) / 2;
        const int x = f.entryRect.x + px / 2;
        const int typedW = impl_->drawText(*f.entry, px, x, y, kEntryText);
        impl_->drawText(f.entryToCome, px, x + typedW, y, kEntryToCome);
    }
    if (!f.notice.empty()) {
        const int px = f.textFontPx;
        const auto lines = impl_->wrap(f.notice, px, f.noticeRect.width);
        const int lineH = TTF_FontLineSkip(impl_->font(px));
        int y = f.noticeRect.y + (f.noticeRect.height - static_cast<int>(lines.size()) * lineH) / 2;
        for (const auto& line : lines) {
            const int w = impl_->measure(line, px);
            impl_->drawText(line, px, f.noticeRect.x + (f.noticeRect.width - w) / 2, y,
                            kNoticeText);
            y += lineH;
        }
    }
    if (f.touchMark) {
        const int radius = f.textFontPx;
        const auto [x, y] = *f.touchMark;
        for (int ring = 0; ring < 3; ++ring) {  // a ring three pixels thick
            frame(r,
                  {x - radius - ring, y - radius - ring, 2 * (radius + ring), 2 * (radius + ring)},
                  kTouchMark);
        }
    }
}

void Display::saveScreenshot(const std::filesystem::path& file) const {
    SDL_Renderer* r = impl_->renderer;
    const Surface surface(SDL_CreateRGBSurfaceWithFormat(0, impl_->width, impl_->height, 32,
                                                         SDL_PIXELFORMAT_ABGR8888));
    if (surface == nullptr) {
        fail("cannot make the screenshot");
    }
    SDL_SetRenderTarget(r, impl_->target.get());
    const int read =
        SDL_RenderReadPixels(r, nullptr, SDL_PIXELFORMAT_ABGR8888, surface->pixels, surface->pitch);
    SDL_SetRenderTarget(r, nullptr);
    const std::string partial = file.string() + ".partial.png";
    const bool saved = read == 0 && IMG_SavePNG(surface.get(), partial.c_str()) == 0;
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

namespace {

constexpr Uint32 kCursorHidesAfterMs = 3000;

}  // namespace

std::vector<InputEvent> Display::poll() {
    std::vector<InputEvent> events;
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
        if (e.type == SDL_QUIT) {
            if (!impl_->lockedDown) {  // no key leads a customer out of the attendant
                events.push_back({InputEvent::Kind::Quit, Key::Escape, 0, 0});
            }
        } else if (e.type == SDL_FINGERDOWN) {
            events.push_back({InputEvent::Kind::Touch, Key::Escape,
                              static_cast<int>(e.tfinger.x * static_cast<float>(impl_->width)),
                              static_cast<int>(e.tfinger.y * static_cast<float>(impl_->height))});
        } else if (e.type == SDL_MOUSEBUTTONDOWN && e.button.which != SDL_TOUCH_MOUSEID) {
            events.push_back({InputEvent::Kind::Touch, Key::Escape, e.button.x, e.button.y});
        } else if (e.type == SDL_MOUSEMOTION && e.motion.which != SDL_TOUCH_MOUSEID) {
            if (!impl_->cursorShown) {
                SDL_ShowCursor(SDL_ENABLE);
                impl_->cursorShown = true;
            }
            impl_->cursorMovedAt = SDL_GetTicks();
        } else if (e.type == SDL_KEYDOWN && e.key.repeat == 0 && e.key.keysym.sym >= SDLK_a &&
                   e.key.keysym.sym <= SDLK_z) {
            InputEvent letter{InputEvent::Kind::Letter, Key::Escape, 0, 0, 0};
            letter.character = static_cast<char>('A' + (e.key.keysym.sym - SDLK_a));
            events.push_back(letter);
        } else if (e.type == SDL_KEYDOWN && e.key.repeat == 0) {
            if (const auto key = keyOf(e.key.keysym.sym)) {
                events.push_back({InputEvent::Kind::Key, *key, 0, 0});
            }
        }
    }
    if (impl_->cursorShown && SDL_GetTicks() - impl_->cursorMovedAt > kCursorHidesAfterMs) {
        SDL_ShowCursor(SDL_DISABLE);
        impl_->cursorShown = false;
    }
    return events;
}

void Display::capture(std::vector<uint8_t>& rgba) const {
    SDL_Renderer* r = impl_->renderer;
    rgba.resize(static_cast<size_t>(impl_->width) * impl_->height * 4);
    SDL_SetRenderTarget(r, impl_->target.get());
    const int read =
        SDL_RenderReadPixels(r, nullptr, SDL_PIXELFORMAT_ABGR8888, rgba.data(), impl_->width * 4);
    SDL_SetRenderTarget(r, nullptr);
    if (read != 0) {
        fail("cannot read the screen back");
    }
}

void Display::simulateKey(Key key) {
    SDL_Event e{};
    e.type = SDL_KEYDOWN;
    e.key.keysym.sym = keycodeOf(key);
    e.key.state = SDL_PRESSED;
    SDL_PushEvent(&e);
}

void Display::simulateLetter(char letter) {
    if (letter < 'A' || letter > 'Z') {
        return;
    }
    SDL_Event e{};
    e.type = SDL_KEYDOWN;
    e.key.keysym.sym = SDLK_a + (letter - 'A');
    e.key.state = SDL_PRESSED;
    SDL_PushEvent(&e);
}

void Display::simulateTouchAt(int x, int y) {
    simulateTouch((x + 0.5) / impl_->width, (y + 0.5) / impl_->height);
}

void Display::simulateTouch(double x, double y) {
    SDL_Event e{};
    e.type = SDL_FINGERDOWN;
    e.tfinger.x = static_cast<float>(x);
    e.tfinger.y = static_cast<float>(y);
    e.tfinger.pressure = 1;
    SDL_PushEvent(&e);
}

void Display::simulateCloseRequest() {
    SDL_Event e{};
    e.type = SDL_QUIT;
    SDL_PushEvent(&e);
}

}  // namespace rosto::ui
