/* Test images on QEMU mps2-an386: the full 4 MiB of SSRAM1 (code, at 0x0, where the vector table must be) and
 * 4 MiB of SSRAM2/3 (data) that QEMU models. Generous stack: test harnesses and reference computations are not
 * what the module budget is about (linker/module_mcu.ld.in is). */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

__stack_reserve = 256K;

INCLUDE sections.ld
