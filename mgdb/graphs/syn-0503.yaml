id: syn-0503
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 2
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2448161066359284, volume: 0.23067737733391228, height: 0.2906525573192239}
- {id: 1, label: BODY, length: 0.08421667271046401, volume: 0.2159140251845419, height: 0.7546296296296297}
- {id: 2, label: LEG_A, length: 0.25357155423625566, volume: 0.23143725575336516,
  height: 0.3029982363315696}
- {id: 3, label: ARM_A, length: 0.2020494826210181, volume: 0.12407729049066435, height: 0.9146384479717814}
- {id: 4, label: HEAD_UPARM, length: 0.2153461837963339, volume: 0.1978940512375163,
  height: 0.9419545596016183}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
