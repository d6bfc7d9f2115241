/* STM32H743: 2 MB flash at 0x08000000; 128 KB DTCM at 0x20000000 for data and stack (the
   fastest RAM, but no DMA reaches it); 512 KB AXI SRAM at 0x24000000 for anything a DMA must
   read or write (section .dma_buffers). */
ENTRY(Reset_Handler)

MEMORY
{
  FLASH  (rx)  : ORIGIN = 0x08000000, LENGTH = 2048K
  DTCM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
  AXISRAM (rwx): ORIGIN = 0x24000000, LENGTH = 512K
}

_stack_size = 16K;

SECTIONS
{
  .vectors : { KEEP(*(.vectors)) } > FLASH

  .text :
  {
    *(.text*)
    *(.rodata*)
    . = ALIGN(4);
  } > FLASH

  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx : { __exidx_start = .; *(.ARM.exidx*) __exidx_end = .; } > FLASH

  .preinit_array : { __preinit_array_start = .; KEEP(*(.preinit_array*)) __preinit_array_end = .; } > FLASH
  .init_array :
  {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array*))
    __init_array_end = .;
  } > FLASH
  .fini_array : { KEEP(*(.fini_array*)) } > FLASH

  _sidata = LOADADDR(.data);
  .data : ALIGN(4)
  {
    _sdata = .;
    *(.data*)
    . = ALIGN(4);
    _edata = .;
  } > DTCM AT > FLASH

  .bss (NOLOAD) : ALIGN(4)
  {
    _sbss = .;
    *(.bss*)
    *(COMMON)
    . = ALIGN(4);
    _ebss = .;
  } > DTCM

  .dma_buffers (NOLOAD) : ALIGN(32) { *(.dma_buffers*) } > AXISRAM

  .stack (NOLOAD) : ALIGN(8)
  {
    . = . + _stack_size;
    _estack = .;
  } > DTCM
}
