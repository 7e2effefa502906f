id: syn-0410
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17450817279021422, volume: 0.10411758106137103,
  height: 0.8104286345558992}
- {id: 1, label: LEG_B, length: 0.23089150364318958, volume: 0.2361718837652867, height: 0.40367765025299274}
- {id: 2, label: BODY, length: 0.07255534720368957, volume: 0.17491304835633345, height: 0.6784083496412262}
- {id: 3, label: HEAD, length: 0.0873281200333743, volume: 0.12105912711769326, height: 0.896404109589041}
- {id: 4, label: LEG_A, length: 0.2606562881502967, volume: 0.2590598002917088, height: 0.263285728164772}
- {id: 5, label: ARM_A, length: 0.1740605681792357, volume: 0.10467855940760687, height: 0.8108705258506406}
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
