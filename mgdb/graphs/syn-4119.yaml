id: syn-4119
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 900
nodes:
- {id: 0, label: LOWBODY, length: 0.12461070674411355, volume: 0.3370801552254784,
  height: 0.5806047593487207}
- {id: 1, label: ARM_B, length: 0.20496215670464052, volume: 0.10410812257460192,
  height: 0.8071559213534522}
- {id: 2, label: LEG_B, length: 0.20597784516432857, volume: 0.17369195771443866,
  height: 0.2117758784425451}
- {id: 3, label: LEG_A, length: 0.21247409414154853, volume: 0.1755653686605112, height: 0.2388007054673721}
- {id: 4, label: BODY, length: 0.015267971265718296, volume: 0.024354342298942865,
  height: 0.7393689986282579}
- {id: 5, label: HEAD, length: 0.08131598274256872, volume: 0.1112003211561622, height: 0.8518518518518519}
- {id: 6, label: ARM_A, length: 0.15539124323708192, volume: 0.07399973236986486,
  height: 0.8580246913580248}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 4]
- [2, 3]
- [4, 5]
- [4, 6]
- [5, 6]
