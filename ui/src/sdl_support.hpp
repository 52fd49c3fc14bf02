#pragma once

// What the display's SDL code stands on: RAII handles for SDL's objects, the libraries started
// for a display's life, the palette in SDL's colours, and filling and framing a rectangle.

#include <SDL.h>
#include <SDL_ttf.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "rosto/ui/layout.hpp"
#include "rosto/ui/palette.hpp"

namespace rosto::ui::sdl_support {

constexpr SDL_Color sdl(Colour c) {
    return {c.r, c.g, c.b, 0xFF};
}
constexpr SDL_Color kCaptionBand = sdl(palette::kCaptionBand);
constexpr SDL_Color kCaptionText = sdl(palette::kCaptionText);
constexpr SDL_Color kHighlightText = sdl(palette::kHighlightText);
constexpr SDL_Color kButtonText = sdl(palette::kButtonText);
constexpr SDL_Color kEntry = sdl(palette::kEntry);
constexpr SDL_Color kEntryText = sdl(palette::kEntryText);
constexpr SDL_Color kEntryToCome = sdl(palette::kEntryToCome);
constexpr SDL_Color kNoticeText = sdl(palette::kNoticeText);
constexpr SDL_Color kKey = sdl(palette::kKey);
constexpr SDL_Color kKeyText = sdl(palette::kKeyText);
constexpr SDL_Color kKeyEdge = sdl(palette::kKeyEdge);
constexpr SDL_Color kCorrect = sdl(palette::kCorrect);
constexpr SDL_Color kCorrectText = sdl(palette::kCorrectText);
constexpr SDL_Color kCancel = sdl(palette::kCancel);
constexpr SDL_Color kCancelText = sdl(palette::kCancelText);
constexpr SDL_Color kConfirm = sdl(palette::kConfirm);
constexpr SDL_Color kConfirmText = sdl(palette::kConfirmText);
constexpr SDL_Color kPressed = sdl(palette::kPressed);
constexpr SDL_Color kPressedText = sdl(palette::kPressedText);
constexpr SDL_Color kDisabled = sdl(palette::kDisabled);
constexpr SDL_Color kDisabledText = sdl(palette::kDisabledText);
constexpr SDL_Color kTouchMark = sdl(palette::kTouchMark);
constexpr SDL_Color kCurtain = sdl(palette::kCurtain);
constexpr SDL_Color kCurtainText = sdl(palette::kCurtainText);

[[noreturn]] inline void fail(const std::string& what) {
    throw std::runtime_error(what + ": " + SDL_GetError());
}

inline SDL_Rect sdl(const Rect& r) {
    return {r.x, r.y, r.width, r.height};
}

// SDL's handles, each freed by its own function when its owner goes.
template <auto Free>
struct Freed {
    template <typename T>
    void operator()(T* p) const {
        Free(p);
    }
};
using Window = std::unique_ptr<SDL_Window, Freed<SDL_DestroyWindow>>;
using Renderer = std::unique_ptr<SDL_Renderer, Freed<SDL_DestroyRenderer>>;
using Texture = std::unique_ptr<SDL_Texture, Freed<SDL_DestroyTexture>>;
using Surface = std::unique_ptr<SDL_Surface, Freed<SDL_FreeSurface>>;
using Font = std::unique_ptr<TTF_Font, Freed<TTF_CloseFont>>;

// SDL's video and SDL_ttf, started for a display's life and stopped after everything made with
// them is gone, so that SDL is left as it was found (a retry after a failure starts clean).
struct Libraries {
    bool video = false;
    bool ttf = false;
    Libraries() = default;
    Libraries(const Libraries&) = delete;
    Libraries& operator=(const Libraries&) = delete;
    ~Libraries() {
        if (ttf) {
            TTF_Quit();
        }
        if (video) {
            SDL_QuitSubSystem(SDL_INIT_VIDEO | SDL_INIT_EVENTS);
        }
    }
};

inline void fill(SDL_Renderer* renderer, const Rect& r, SDL_Color c) {
    SDL_SetRenderDrawColor(renderer, c.r, c.g, c.b, c.a);
    const SDL_Rect rect = sdl(r);
    SDL_RenderFillRect(renderer, &rect);
}

// An edge one pixel wide just inside `r`.
inline void frame(SDL_Renderer* renderer, const Rect& r, SDL_Color c) {
    SDL_SetRenderDrawColor(renderer, c.r, c.g, c.b, 255);
    const SDL_Rect rect{r.x, r.y, r.width, r.height};
    SDL_RenderDrawRect(renderer, &rect);
}

}  // namespace rosto::ui::sdl_support
