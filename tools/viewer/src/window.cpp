// The SDL2 window (usvviewer/window.hpp).
#include "usvviewer/window.hpp"

#include "usv/error.hpp"

#include <SDL.h>
#include <optional>

namespace usv::viewer {
namespace {

// The SDL key each Key is injected as, in Key order.
constexpr SDL_Keycode kKeycodes[kNumKeys] = {SDLK_UP,    SDLK_DOWN,   SDLK_LEFT, SDLK_RIGHT,
                                             SDLK_SPACE, SDLK_PERIOD, SDLK_PLUS, SDLK_MINUS,
                                             SDLK_r,     SDLK_n,      SDLK_q,    SDLK_ESCAPE};

std::optional<Key> key_of(SDL_Keycode code) {
  switch (code) {
    case SDLK_EQUALS:  // + without shift on most layouts
    case SDLK_KP_PLUS:
      return Key::kPlus;
    case SDLK_KP_MINUS:
      return Key::kMinus;
    default:
      for (int k = 0; k < kNumKeys; ++k) {
        if (kKeycodes[k] == code) return static_cast<Key>(k);
      }
      return std::nullopt;
  }
}

}  // namespace

struct Window::Impl {
  SDL_Window* window = nullptr;
  SDL_Renderer* renderer = nullptr;
  SDL_Texture* texture = nullptr;
  int width = 0, height = 0;
};

namespace {

// Destroys what was created, in reverse order, and leaves the video subsystem.
void release(Window::Impl& m) {
  if (m.texture != nullptr) SDL_DestroyTexture(m.texture);
  if (m.renderer != nullptr) SDL_DestroyRenderer(m.renderer);
  if (m.window != nullptr) SDL_DestroyWindow(m.window);
  m = Window::Impl{};
  SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

}  // namespace

Window::Window(const std::string& title, int width, int height) : impl_(std::make_unique<Impl>()) {
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
    throw InputError(std::string("cannot open a window: ") + SDL_GetError() +
                     " (is DISPLAY set to a running X server, e.g. Xvfb?)");
  }
  Impl& m = *impl_;
  m.width = width;
  m.height = height;
  m.window = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width,
                              height, SDL_WINDOW_SHOWN);
  // an accelerated renderer where there is one, else software (Xvfb has no GPU)
  if (m.window != nullptr) m.renderer = SDL_CreateRenderer(m.window, -1, 0);
  if (m.window != nullptr && m.renderer == nullptr) {
    m.renderer = SDL_CreateRenderer(m.window, -1, SDL_RENDERER_SOFTWARE);
  }
  if (m.renderer != nullptr) {
    m.texture = SDL_CreateTexture(m.renderer, SDL_PIXELFORMAT_ARGB8888, SDL_TEXTUREACCESS_STREAMING,
                                  width, height);
  }
  if (m.texture == nullptr) {
    const std::string reason = SDL_GetError();
    release(m);
    throw InputError("cannot open a window: " + reason);
  }
}

Window::~Window() { release(*impl_); }

void Window::show(const Image& image) {
  Impl& m = *impl_;
  if (image.width != m.width || image.height != m.height) return;
  SDL_UpdateTexture(m.texture, nullptr, image.pixels.data(), image.width * 4);
  SDL_RenderClear(m.renderer);
  SDL_RenderCopy(m.renderer, m.texture, nullptr, nullptr);
  SDL_RenderPresent(m.renderer);
}

bool Window::poll(const std::function<void(Key, bool)>& on_key, bool keep_keys_on_focus_loss) {
  bool open = true;
  SDL_Event event;
  while (SDL_PollEvent(&event) != 0) {
    if (event.type == SDL_QUIT) open = false;
    if (event.type == SDL_WINDOWEVENT && event.window.event == SDL_WINDOWEVENT_FOCUS_LOST &&
        !keep_keys_on_focus_loss) {
      // no key-up events reach a window without focus: release everything now
      for (int k = 0; k < kNumKeys; ++k) on_key(static_cast<Key>(k), false);
    }
    if ((event.type == SDL_KEYDOWN || event.type == SDL_KEYUP) && event.key.repeat == 0) {
      const std::optional<Key> key = key_of(event.key.keysym.sym);
      if (key) on_key(*key, event.type == SDL_KEYDOWN);
    }
  }
  return open;
}

void Window::inject(Key key, bool down) {
  SDL_Event event{};
  event.type = down ? SDL_KEYDOWN : SDL_KEYUP;
  event.key.timestamp = SDL_GetTicks();
  event.key.windowID = SDL_GetWindowID(impl_->window);
  event.key.state = down ? SDL_PRESSED : SDL_RELEASED;
  event.key.repeat = 0;
  event.key.keysym.sym = kKeycodes[static_cast<int>(key)];
  event.key.keysym.scancode = SDL_GetScancodeFromKey(event.key.keysym.sym);
  SDL_PushEvent(&event);
}

std::string Window::driver() const {
  const char* name = SDL_GetCurrentVideoDriver();
  return name != nullptr ? name : "";
}

}  // namespace usv::viewer
