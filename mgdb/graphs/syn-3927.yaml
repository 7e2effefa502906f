id: syn-3927
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2700
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2700
nodes:
- {id: 0, label: LEG_A, length: 0.17978720996640382, volume: 0.11254564423578509,
  height: 0.29310344827586204}
- {id: 1, label: LEG_B, length: 0.06714292942233718, volume: 0.1421491914449661, height: 0.6810344827586208}
- {id: 2, label: LEG_A, length: 0.05280038171945359, volume: 0.1111111111111111, height: 0.706896551724138}
- {id: 3, label: LEG_B, length: 0.0754622435579181, volume: 0.03886280646844027, height: 0.5732758620689656}
- {id: 4, label: BODY, length: 0.07182430735426673, volume: 0.17579551382368283, height: 0.8297413793103448}
- {id: 5, label: LEG_A, length: 0.15359912157094188, volume: 0.10302556077203964,
  height: 0.42426108374384236}
- {id: 6, label: ARM_B, length: 0.15395001208814052, volume: 0.09859154929577466,
  height: 0.8001847290640395}
- {id: 7, label: ARM_A, length: 0.1570605804351645, volume: 0.09833072509128847, height: 0.7682360742705571}
- {id: 8, label: HEAD, length: 0.08837321388537361, volume: 0.11958789775691185, height: 0.924030172413793}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 6]
- [4, 7]
- [4, 8]
- [6, 7]
- [6, 8]
- [7, 8]
