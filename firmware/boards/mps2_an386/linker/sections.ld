/* Output sections shared by every mps2-an386 image. The including script defines the FLASH and RAM regions and
 * __stack_reserve (bytes). RAM layout, low to high:
 *   .stack        main stack reserve; the stack grows down towards ORIGIN(RAM), so an overflow runs off the bottom
 *                 of RAM into unmapped memory and faults instead of silently overwriting .data/.bss
 *   .data         initialised data (copied from flash by the startup code)
 *   .bss          zero-initialised data
 *   .fault_stack  the stack the exception reporter switches to (the main stack may be what overflowed)
 * Everything the linker places must fit the regions, so a script with the module MCU's sizes turns "over budget"
 * into a link error.
 */
ENTRY(vertebra_reset_handler)

__fault_stack_reserve = 256;

SECTIONS
{
  .isr_vector ORIGIN(FLASH) :
  {
    KEEP(*(.isr_vector))
  } > FLASH

  .text :
  {
    *(.text .text.* .gnu.linkonce.t.*)
    *(.rodata .rodata.* .gnu.linkonce.r.*)
    . = ALIGN(4);
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
    __init_array_start = .;
    KEEP(*(SORT_BY_INIT_PRIORITY(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
    . = ALIGN(4);
  } > FLASH

  /* Unwind index entries still come with some library objects (marked "cannot unwind"); they are tiny. The bounds
   * are what libgcc's unwinder looks for, should code built with exceptions ever reach it. */
  .ARM.exidx :
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH

  .ARM.extab :
  {
    *(.ARM.extab* .gnu.linkonce.armextab.*)
  } > FLASH

  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    __stack_limit = .;
    . = . + __stack_reserve;
    . = ALIGN(8);
    __stack_top = .;
  } > RAM

  .data :
  {
    . = ALIGN(4);
    __data_start = .;
    *(.data .data.* .gnu.linkonce.d.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > FLASH
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    __bss_start = .;
    *(.bss .bss.* .gnu.linkonce.b.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  .fault_stack (NOLOAD) :
  {
    . = ALIGN(8);
    . = . + __fault_stack_reserve;
    . = ALIGN(8);
    __fault_stack_top = .;
  } > RAM

  __ram_start = ORIGIN(RAM);
  __ram_end = ORIGIN(RAM) + LENGTH(RAM);

  /* Static destructors never run on this board (see startup.cpp). */
  /DISCARD/ :
  {
    *(.fini_array .fini_array.*)
  }
}
