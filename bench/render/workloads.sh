# The thesis's Table 7.1 workloads as arguments of openfab_bench_render,
# shared by the benchmark scripts (sourced; needs $root):
#  - Spikes: displaced micro-spikes with a zebra layer by distance() on the
#    armadillo standing in for the rhino, lifted 1 mm so its spikes clear
#    the plate;
#  - the insect-in-amber and marble-table samples, scaled to each size
#    along their longest side.
fablets="$root/samples/fablets"
spikes_uniforms='{"light": "a", "dark": "b", "core": "a", "height": 0.8, "period": 2.0, "stripe": 3.0, "depth": 0.8}'
spikes_args=(--lift-mm 1 --fablet "$fablets/Spikes.ofl" --uniforms "$spikes_uniforms" --dither floyd-steinberg)
world_samples=(insect-in-amber marble-table)
