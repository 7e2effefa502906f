id: syn-0039
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15906116905148812, volume: 0.07286870931893952,
  height: 0.9020687354020689}
- {id: 1, label: LOWBODY, length: 0.08509152163095197, volume: 0.20828702968725193,
  height: 0.6627627627627628}
- {id: 2, label: BODY, length: 0.017183921586707562, volume: 0.01889188760120654,
  height: 0.7837837837837838}
- {id: 3, label: LEG_B, length: 0.24578177632474377, volume: 0.247023337037625, height: 0.31015161502966376}
- {id: 4, label: HEAD, length: 0.08426183208023305, volume: 0.11890776313700586, height: 0.9107545045045043}
- {id: 5, label: LEG_A, length: 0.24664992923219123, volume: 0.23813303698999838,
  height: 0.2661574618096357}
- {id: 6, label: ARM_A, length: 0.1619698500936842, volume: 0.0958882362279727, height: 0.7884491634491633}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 6]
- [3, 5]
