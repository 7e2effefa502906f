id: syn-2561
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.21096232821731623, volume: 0.2207722751096374, height: 0.2916666666666667}
- {id: 1, label: LOWBODY, length: 0.09034574915589465, volume: 0.23414268905765323,
  height: 0.6551796157059315}
- {id: 2, label: ARM_B, length: 0.167656800749561, volume: 0.09551823724462509, height: 0.6907322068612392}
- {id: 3, label: LEG_A, length: 0.23880808197046985, volume: 0.23670980853567228,
  height: 0.26857142857142857}
- {id: 4, label: BODY, length: 0.014982827922090968, volume: 0.013691303882768211,
  height: 0.7857142857142857}
- {id: 5, label: HEAD, length: 0.0828830632946168, volume: 0.1087816878810568, height: 0.904295051353875}
- {id: 6, label: ARM_A, length: 0.1943611486900506, volume: 0.09038399828858702, height: 0.8119488536155204}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
