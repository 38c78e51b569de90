/* STM32F405RG (Cortex-M4F), QEMU machine netduinoplus2: 1 MiB flash at 0x08000000 (aliased
   at 0, where the core boots), and the chip's 128 KiB of contiguous SRAM (SRAM1 + SRAM2).
   QEMU's model maps 192 KiB there; the real chip's other 64 KiB are CCM at 0x10000000,
   which this firmware does not use, so it fits the real part. */
MEMORY
{
  FLASH : ORIGIN = 0x08000000, LENGTH = 1024K
  RAM   : ORIGIN = 0x20000000, LENGTH = 128K
}
