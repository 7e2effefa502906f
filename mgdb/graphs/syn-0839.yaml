id: syn-0839
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.16695791552672629, volume: 0.10583398932913496,
  height: 0.8526936026936026}
- {id: 1, label: LEG_B, length: 0.23263597062611474, volume: 0.24175631942622233,
  height: 0.2602657004830917}
- {id: 2, label: BODY, length: 0.06492452849037608, volume: 0.17983031575264585, height: 0.6675925925925928}
- {id: 3, label: HEAD, length: 0.13888851031893287, volume: 0.1393335082655471, height: 0.9296296296296297}
- {id: 4, label: LEG_A, length: 0.22963515951112373, volume: 0.23073558995889093,
  height: 0.2602657004830917}
- {id: 5, label: ARM_A, length: 0.16695791552672629, volume: 0.10251027726755883,
  height: 0.8526936026936026}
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
