id: syn-3933
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2880
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2880
nodes:
- {id: 0, label: LEG_B, length: 0.23442344942810836, volume: 0.2280768258781906, height: 0.3300813008130081}
- {id: 1, label: LEG_A, length: 0.2339073188156279, volume: 0.23742734394743492, height: 0.3349593495934959}
- {id: 2, label: BODY, length: 0.07839146353894579, volume: 0.1995198382613091, height: 0.7795959595959595}
- {id: 3, label: ARM_B, length: 0.1633641589025191, volume: 0.0960323477381855, height: 0.7294276094276096}
- {id: 4, label: ARM_A, length: 0.19062035840590952, volume: 0.10462471569370736,
  height: 0.7129780564263325}
- {id: 5, label: HEAD, length: 0.0992932509088893, volume: 0.1343189284811726, height: 0.927486631016043}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
