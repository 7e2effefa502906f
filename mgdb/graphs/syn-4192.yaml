id: syn-4192
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 630
nodes:
- {id: 0, label: ARM_A, length: 0.15764168932706532, volume: 0.11071849234393404,
  height: 0.715}
- {id: 1, label: BODY, length: 0.014726011011848653, volume: 0.013087292239235701,
  height: 0.763888888888889}
- {id: 2, label: LEG_A, length: 0.2576769462846442, volume: 0.2422457793482528, height: 0.2778906955736224}
- {id: 3, label: LOWBODY, length: 0.07003301668448088, volume: 0.15299044627666533,
  height: 0.6590608465608466}
- {id: 4, label: LEG_B, length: 0.27047085261421416, volume: 0.2422457793482528, height: 0.31147717484926785}
- {id: 5, label: HEAD, length: 0.0933725838132795, volume: 0.13741656851197487, height: 0.8888888888888888}
- {id: 6, label: ARM_B, length: 0.1360789002644672, volume: 0.10129564193168433, height: 0.7003968253968254}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
