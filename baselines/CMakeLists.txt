# imitate::baselines: NLopt, Ipopt and OMPL behind the shared Method interface. Filled by the
# baseline issues; an interface target until then.
add_library(imitate_baselines INTERFACE)
add_library(imitate::baselines ALIAS imitate_baselines)
set_target_properties(imitate_baselines PROPERTIES EXPORT_NAME baselines)
target_link_libraries(imitate_baselines INTERFACE imitate_core)
install(TARGETS imitate_baselines EXPORT imitateTargets)
