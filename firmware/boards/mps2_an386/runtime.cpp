// The C and C++ runtime hooks a heap-free, exception-free image still needs. Defining them here keeps the images
// away from the library versions, which pull in stdio (assert, abort), the exception runtime (libstdc++'s
// std::__throw_* helpers allocate an exception object) or a registry of destructors.
#include <bits/functexcept.h>

#include "firmware/boards/mps2_an386/board.hpp"

extern "C" {

// Static destructors never run (a module never leaves main, a test image exits through semihosting), so there is
// nothing to register. __aeabi_atexit is the ARM EABI entry the compiler calls; __cxa_atexit the generic one.
int __cxa_atexit(void (*)(void*), void*, void*) { return 0; }
int __aeabi_atexit(void*, void (*)(void*), void*) { return 0; }
void* __dso_handle = nullptr;

[[noreturn]] void __cxa_pure_virtual() { vertebra::board::panic("pure virtual function called", nullptr, 0); }

[[noreturn]] void abort() { vertebra::board::panic("abort()", nullptr, 0); }

[[noreturn]] void __assert_func(const char* file, int line, const char*, const char* expression) {
  vertebra::board::panic(expression, file, line);
}

[[noreturn]] void _exit(int status) { vertebra::board::exit(status); }

}  // extern "C"

// libstdc++ calls these where it would raise an exception; with -fno-exceptions the program cannot recover, so report and stop.
namespace std {

void __throw_bad_exception() { vertebra::board::panic("std::bad_exception", nullptr, 0); }
void __throw_bad_alloc() { vertebra::board::panic("std::bad_alloc", nullptr, 0); }
void __throw_bad_array_new_length() { vertebra::board::panic("std::bad_array_new_length", nullptr, 0); }
void __throw_bad_cast() { vertebra::board::panic("std::bad_cast", nullptr, 0); }
void __throw_bad_typeid() { vertebra::board::panic("std::bad_typeid", nullptr, 0); }
void __throw_logic_error(const char* what) { vertebra::board::panic(what, nullptr, 0); }
void __throw_domain_error(const char* what) { vertebra::board::panic(what, nullptr, 0); }
void __throw_invalid_argument(const char* what) { vertebra::board::panic(what, nullptr, 0); }
void __throw_length_error(const char* what) { vertebra::board::panic(what, nullptr, 0); }
void __throw_out_of_range(const char* what) { vertebra::board::panic(what, nullptr, 0); }
void __throw_out_of_range_fmt(const char* format, ...) { vertebra::board::panic(format, nullptr, 0); }
void __throw_runtime_error(const char* what) { vertebra::board::panic(what, nullptr, 0); }
void __throw_range_error(const char* what) { vertebra::board::panic(what, nullptr, 0); }
void __throw_overflow_error(const char* what) { vertebra::board::panic(what, nullptr, 0); }
void __throw_underflow_error(const char* what) { vertebra::board::panic(what, nullptr, 0); }
void __throw_bad_function_call() { vertebra::board::panic("std::bad_function_call", nullptr, 0); }

}  // namespace std
