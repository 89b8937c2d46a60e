/* The MPS2 boards QEMU models (AN386: Cortex-M4, AN500: Cortex-M7): code in
 * SSRAM1 from address 0, where the core reads its vector table; data in
 * SSRAM2 from 0x20000000. */
MEMORY {
  CODE (rx) : ORIGIN = 0x00000000, LENGTH = 4M
  DATA (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
SECTIONS {
  .text : { KEEP(*(.vectors)) *(.text*) *(.rodata*) } > CODE
  .data : { *(.data*) } > DATA
  .bss : { __bss_start__ = .; *(.bss*) *(COMMON) . = ALIGN(4); __bss_end__ = .; } > DATA
  __stack_top__ = ORIGIN(DATA) + LENGTH(DATA);
}
