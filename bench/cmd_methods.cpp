// `ssaobench methods`: lists the SSAO methods of the registry, with each
// one's citation, the quantity it estimates, how its sample count maps onto
// its loops, and its parameters.
#include <iostream>

#include "bench/commands.h"
#include "renderers/ssao/registry.h"

namespace ssao {

Subcommand add_methods_command(CLI::App& app) {
    CLI::App* sub = app.add_subcommand("methods", "List the SSAO methods: citation, estimated "
                                                  "quantity, how samples map onto loops");
    return {sub, [] {
                for (const SsaoMethod& m : ssao_methods()) {
                    std::cout << m.name << "\n  cites:     " << m.citation
                              << "\n  estimates: " << m.estimates << "\n  samples:   " << m.samples
                              << " (N >= " << m.min_samples << ", at most " << kMaxSamples << ")\n";
                    for (const MethodParam& p : m.params) {
                        std::cout << "  --param " << p.name << "=" << p.default_value << "  "
                                  << p.help << "\n";
                    }
                }
            }};
}

} // namespace ssao
