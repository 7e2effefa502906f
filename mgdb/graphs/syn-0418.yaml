id: syn-0418
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.17933264779796598, volume: 0.13440919641870236,
  height: 0.9019524617996605}
- {id: 1, label: LEG_B, length: 0.245411527347014, volume: 0.24284293135846136, height: 0.26511758118700995}
- {id: 2, label: BODY, length: 0.0721173056601791, volume: 0.1844810434398143, height: 0.6521381578947368}
- {id: 3, label: HEAD, length: 0.07489327754806666, volume: 0.0793633248590693, height: 0.867543859649123}
- {id: 4, label: LEG_A, length: 0.24891259384880818, volume: 0.23234221288825024,
  height: 0.2648376259798431}
- {id: 5, label: ARM_A, length: 0.179332647797966, volume: 0.12656129103570243, height: 0.9019524617996605}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
