id: syn-1386
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 2
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2662570615437167, volume: 0.242989435241946, height: 0.26911054276783175}
- {id: 1, label: LOWBODY, length: 0.07927817358148202, volume: 0.1887309247424025,
  height: 0.7318840579710145}
- {id: 2, label: LEG_A, length: 0.25148585199256346, volume: 0.242989435241946, height: 0.29170521122417514}
- {id: 3, label: ARM_B, length: 0.16995352997818405, volume: 0.12469023085952785,
  height: 0.8856107660455486}
- {id: 4, label: BODY, length: 0.026637241658342012, volume: 0.0376940133037694, height: 0.8695652173913044}
- {id: 5, label: HEAD, length: 0.037583273224214744, volume: 0.10173470718664405,
  height: 0.9492753623188407}
- {id: 6, label: ARM_A, length: 0.16880486802149694, volume: 0.061171253423764185,
  height: 0.894552723638181}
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
