id: syn-2565
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24042607308784297, volume: 0.24291155311045284,
  height: 0.25928582815239914}
- {id: 1, label: LOWBODY, length: 0.0798356028159337, volume: 0.21773169699534492,
  height: 0.6763775971093046}
- {id: 2, label: LEG_A, length: 0.2501974839568009, volume: 0.24153618281845116, height: 0.2592858281523992}
- {id: 3, label: ARM_B, length: 0.17511298042581883, volume: 0.09617012272534915,
  height: 0.7487065779748708}
- {id: 4, label: BODY, length: 0.014877923845336415, volume: 0.015234870926787984,
  height: 0.7940379403794038}
- {id: 5, label: HEAD, length: 0.07328998667678144, volume: 0.10569191705459163, height: 0.908028455284553}
- {id: 6, label: ARM_A, length: 0.16625994919148576, volume: 0.08072365636902244,
  height: 0.6891514227642278}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
