id: syn-4647
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 105
nodes:
- {id: 0, label: ARM_B, length: 0.16529686284112613, volume: 0.09616583541147133,
  height: 0.7772530499803227}
- {id: 1, label: UNLABELED, length: 0.013125825481974985, volume: 0.00529925187032419,
  height: 0.7907647907647908}
- {id: 2, label: HEAD, length: 0.07246355228120799, volume: 0.11619389027431423, height: 0.9025974025974025}
- {id: 3, label: BODY, length: 0.08611400930028543, volume: 0.21150249376558602, height: 0.6563251563251564}
- {id: 4, label: LEG_B, length: 0.2214661533467424, volume: 0.2377649625935162, height: 0.27892561983471076}
- {id: 5, label: ARM_A, length: 0.1971691463004778, volume: 0.10146508728179551, height: 0.8970152654363183}
- {id: 6, label: LEG_A, length: 0.2443644504481853, volume: 0.23160847880299254, height: 0.27018633540372666}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
