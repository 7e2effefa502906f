id: syn-3319
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWBODY, length: 0.07143075578681515, volume: 0.14858577200930573,
  height: 0.6688311688311689}
- {id: 1, label: LEG_B, length: 0.250253307482632, volume: 0.23643932900697928, height: 0.3033189033189033}
- {id: 2, label: ARM_B, length: 0.17198958245074392, volume: 0.11632178278437613,
  height: 0.8000000000000002}
- {id: 3, label: LEG_A, length: 0.23766493350479595, volume: 0.24801028529447774,
  height: 0.2743175192154783}
- {id: 4, label: BODY, length: 0.016842185359794874, volume: 0.026876454022284803,
  height: 0.7727272727272727}
- {id: 5, label: HEAD, length: 0.09202950599644613, volume: 0.12874984694502264, height: 0.8961038961038961}
- {id: 6, label: ARM_A, length: 0.15978972941877206, volume: 0.09501652993755355,
  height: 0.7729511867442901}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
