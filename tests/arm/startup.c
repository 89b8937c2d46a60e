/* The smallest start a Cortex-M board needs under QEMU: a vector table with
 * the stack and the reset handler, .bss zeroed (QEMU loads .data in place),
 * the FPU switched on where there is one, and semihosting for the output and
 * the exit status. No C library. */
#include <stdint.h>

int main(void);
void put(const char* text);
extern uint32_t __bss_start__, __bss_end__, __stack_top__;

static void semihost(uint32_t operation, const void* argument) {
  register uint32_t r0 __asm__("r0") = operation;
  register const void* r1 __asm__("r1") = argument;
  __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
}

void put(const char* text) { semihost(0x04, text); } /* SYS_WRITE0 */

static void finish(int status) { /* SYS_EXIT: application exit, or a run-time error */
  semihost(0x18, (const void*)(uintptr_t)(status == 0 ? 0x20026u : 0x20024u));
  for (;;) {
  }
}

void reset(void);
void reset(void) {
  volatile uint32_t* word;
  for (word = &__bss_start__; word < &__bss_end__; ++word) *word = 0;
#if defined(__ARM_FP)
  *(volatile uint32_t*)0xE000ED88u |= 0xFu << 20; /* CPACR: CP10 and CP11, full access */
  __asm__ volatile("dsb\n\tisb");
#endif
  finish(main());
}

__attribute__((section(".vectors"), used)) static const void* const vectors[2] = {&__stack_top__, (const void*)reset};
