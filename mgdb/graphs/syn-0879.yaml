id: syn-0879
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.163492692559756, volume: 0.11010531813038558, height: 0.7317460317460317}
- {id: 1, label: LEG_B, length: 0.25017953400014786, volume: 0.2444947340934807, height: 0.27904761904761904}
- {id: 2, label: LOWBODY, length: 0.08542568192499238, volume: 0.2021934023848899,
  height: 0.6636904761904762}
- {id: 3, label: BODY, length: 0.01922175700972012, volume: 0.013230046131081905,
  height: 0.7928571428571428}
- {id: 4, label: HEAD, length: 0.07946959870087464, volume: 0.1238576029245365, height: 0.9071428571428573}
- {id: 5, label: LEG_A, length: 0.23464624284474664, volume: 0.21342153364087388,
  height: 0.2711904761904762}
- {id: 6, label: ARM_A, length: 0.13839282236114553, volume: 0.09139176603707894,
  height: 0.7032467532467533}
- {id: 7, label: UNLABELED, length: 0.02917167059861699, volume: 0.0013055966576725562,
  height: 0.5457142857142857}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
