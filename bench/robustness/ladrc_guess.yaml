# linear ADRC with the shipped bandwidths (controller/linear_adrc.hpp defaults)
type: ladrc
observer_bandwidth_radps: 400
controller_bandwidth_radps: 50
