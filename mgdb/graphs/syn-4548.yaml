id: syn-4548
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 375
nodes:
- {id: 0, label: ARM_B, length: 0.17301903267988938, volume: 0.10381226555003054,
  height: 0.7525832376578644}
- {id: 1, label: BODY, length: 0.09416470246169702, volume: 0.20343714559888335, height: 0.64212271973466}
- {id: 2, label: HEAD, length: 0.08937431734818632, volume: 0.12544709063944864, height: 0.8871268656716417}
- {id: 3, label: LEG_B, length: 0.2228680661080563, volume: 0.25272616243566254, height: 0.2613322277501382}
- {id: 4, label: ARM_A, length: 0.19019828920571447, volume: 0.09962488004885282,
  height: 0.7368711995577666}
- {id: 5, label: LEG_A, length: 0.23037559219645645, volume: 0.21495245572712204,
  height: 0.28418513493140357}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
