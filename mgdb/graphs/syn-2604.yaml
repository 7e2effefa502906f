id: syn-2604
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 1
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.019996672601552797, volume: 0.002636296530633766,
  height: 0.5301204819277109}
- {id: 1, label: ARM_B, length: 0.15436666614122857, volume: 0.10545186122535063,
  height: 0.7166731441896619}
- {id: 2, label: UNLABELED, length: 0.016111005025213662, volume: 0.0005272593061267532,
  height: 0.536144578313253}
- {id: 3, label: LEG_B, length: 0.2432641936277498, volume: 0.2420120215121797, height: 0.2734785295026259}
- {id: 4, label: BODY, length: 0.0827175041743949, volume: 0.1868606980913213, height: 0.6809738955823293}
- {id: 5, label: HEAD, length: 0.08566249213325192, volume: 0.11230623220499841, height: 0.896921017402945}
- {id: 6, label: LEG_A, length: 0.22418480271217986, volume: 0.2593061267531372, height: 0.2955153949129853}
- {id: 7, label: ARM_A, length: 0.17369666358442842, volume: 0.09089950437625224,
  height: 0.6798101496896679}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
