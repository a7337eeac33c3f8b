// CMSDK APB UART 0 of the mps2-an386, transmit only (QEMU: the first serial port, standard output under
// -nographic). Polled: write() waits while the transmit buffer is full.
#pragma once

namespace vertebra::board::uart0 {

void init();
void write(const char* text);

}  // namespace vertebra::board::uart0
