id: syn-0184
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: wave_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.19403994004387287, volume: 0.10209129750393524,
  height: 0.8285326086956522}
- {id: 1, label: LEG_B, length: 0.23935402262342265, volume: 0.24720785548309723,
  height: 0.2411812961443806}
- {id: 2, label: BODY, length: 0.07396217572742411, volume: 0.18979087024960647, height: 0.6038647342995169}
- {id: 3, label: HEAD, length: 0.08500894779917438, volume: 0.11813207405741699, height: 0.8140732265446223}
- {id: 4, label: LEG_A, length: 0.23935402262342256, volume: 0.23768832921070385,
  height: 0.2409762100082034}
- {id: 5, label: ARM_A, length: 0.16828089118268327, volume: 0.10508957349524024,
  height: 0.6718092566619915}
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
