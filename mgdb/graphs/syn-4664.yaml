id: syn-4664
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 285
nodes:
- {id: 0, label: ARM_A, length: 0.17712421627380814, volume: 0.10306030603060305,
  height: 0.6660092044707429}
- {id: 1, label: BODY, length: 0.1061781356453114, volume: 0.20814581458145814, height: 0.6544159544159545}
- {id: 2, label: HEAD_UPARM, length: 0.1290528947543218, volume: 0.22982298229822978,
  height: 0.8779914529914528}
- {id: 3, label: LEG_A, length: 0.2931288518815107, volume: 0.2379237923792379, height: 0.265224358974359}
- {id: 4, label: LEG_B, length: 0.07350876251865877, volume: 0.12353735373537353,
  height: 0.5170940170940171}
- {id: 5, label: LEG_A, length: 0.0418840971988656, volume: 0.0111011101110111, height: 0.41086691086691085}
- {id: 6, label: LEG_B, length: 0.17912304172752355, volume: 0.08640864086408641,
  height: 0.25737524124620903}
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
