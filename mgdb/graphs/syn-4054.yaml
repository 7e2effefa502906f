id: syn-4054
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1890
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1890
nodes:
- {id: 0, label: ARM_B, length: 0.18470364757830174, volume: 0.09462013355171979,
  height: 0.8192488262910799}
- {id: 1, label: HEAD, length: 0.07694834904640839, volume: 0.11036915711225904, height: 0.7901769591910437}
- {id: 2, label: BODY, length: 0.016147668822234416, volume: 0.01398513292175885,
  height: 0.7057902973395931}
- {id: 3, label: LEG_B, length: 0.2076462577900358, volume: 0.1939019780773592, height: 0.24308815858111632}
- {id: 4, label: LOWBODY, length: 0.11229542749287168, volume: 0.29998740078115155,
  height: 0.5558685446009389}
- {id: 5, label: ARM_A, length: 0.17797742290011304, volume: 0.10318760236865315,
  height: 0.8069059518400727}
- {id: 6, label: LEG_A, length: 0.22428122637003492, volume: 0.18394859518709838,
  height: 0.23450102323341757}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
