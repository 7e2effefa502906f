id: syn-3021
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 2
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY, length: 0.08400962635474775, volume: 0.18413660555884095, height: 0.7752002209334439}
- {id: 1, label: LEG_B, length: 0.2439107480773339, volume: 0.24246008279124778, height: 0.30633802816901406}
- {id: 2, label: LEG_A, length: 0.2453390865891984, volume: 0.2446037847427558, height: 0.31830985915492954}
- {id: 3, label: ARM_A, length: 0.1978611625050875, volume: 0.12352158486102897, height: 0.9277279840660122}
- {id: 4, label: HEAD_UPARM, length: 0.20392673378074436, volume: 0.2049083382613838,
  height: 0.9564776043649285}
- {id: 5, label: UNLABELED, length: 0.024952642692888195, volume: 0.00036960378474275584,
  height: 0.8816901408450705}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [4, 5]
