#pragma once
// rounded_as_printed: the double a file holds after `v` is printed with `decimals` digits after
// the point (correctly rounded, as printf and fmt print) and read back. Evaluators that read
// files see these values, so in-memory evaluation rounds the same way. Exact for every double,
// halfway cases included; fast (no printing) away from them.

namespace motbench {

double rounded_as_printed(double v, int decimals);

}  // namespace motbench
