id: syn-4365
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 570
nodes:
- {id: 0, label: LEG_B, length: 0.22942879027445415, volume: 0.16823775857554332,
  height: 0.1972922502334267}
- {id: 1, label: LEG_A, length: 0.20916136728353604, volume: 0.16732128829536527,
  height: 0.22427133015368306}
- {id: 2, label: LOWBODY, length: 0.1281162017715215, volume: 0.33647551715108664,
  height: 0.5820261437908496}
- {id: 3, label: ARM_A, length: 0.16437130509561593, volume: 0.10827441738675046,
  height: 0.8310924369747901}
- {id: 4, label: BODY, length: 0.018750849952101984, volume: 0.02435192458758837,
  height: 0.7352941176470589}
- {id: 5, label: HEAD, length: 0.07835063844654386, volume: 0.11416601204503797, height: 0.8345098039215686}
- {id: 6, label: ARM_B, length: 0.1718208471762265, volume: 0.08117308195862791, height: 0.8668067226890757}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
