id: syn-1334
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16660712148036516, volume: 0.1295108259823577, height: 0.6450947061680428}
- {id: 1, label: LEG_B, length: 0.2174458241523113, volume: 0.13111467522052928, height: 0.19681245366938477}
- {id: 2, label: LEG_A, length: 0.061022820008247686, volume: 0.12309542902967123,
  height: 0.5140845070422535}
- {id: 3, label: HEAD, length: 0.07850343752016055, volume: 0.11186848436246995, height: 0.9146803900325027}
- {id: 4, label: BODY, length: 0.08759472042496734, volume: 0.20061480887463248, height: 0.6911764705882353}
- {id: 5, label: ARM_A, length: 0.16996261392830436, volume: 0.07671745522587545,
  height: 0.840669014084507}
- {id: 6, label: LEG_A, length: 0.2188634624856437, volume: 0.22707832130446406, height: 0.4699777613046701}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
