<?xml version="1.0" encoding="UTF-8"?>
<!-- The MIME types of glTF 2.0 files (IANA: model/gltf+json, model/gltf-binary), for the
     thumbnailer entry rasterpipe.thumbnailer. Installed as share/mime/packages/rasterpipe.xml.
     A .glb starts with the magic "glTF" (glTF 2.0 §4.4.2, "Header"); a .gltf is JSON with
     no magic of its own, known by its extension. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="model/gltf+json">
    <comment>glTF model</comment>
    <acronym>glTF</acronym>
    <expanded-acronym>GL Transmission Format</expanded-acronym>
    <sub-class-of type="application/json"/>
    <glob pattern="*.gltf"/>
  </mime-type>
  <mime-type type="model/gltf-binary">
    <comment>glTF model</comment>
    <acronym>glTF</acronym>
    <expanded-acronym>GL Transmission Format</expanded-acronym>
    <magic>
      <match type="string" value="glTF" offset="0"/>
    </magic>
    <glob pattern="*.glb"/>
  </mime-type>
</mime-info>
