<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.motionevo.motionevo</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>MotionEvo</name>
  <summary>Grow families of motion variants from one clip</summary>
  <description>
    <p>
      MotionEvo grows whole families of stylised motion variants from one input clip by
      interactive evolution. A meta-designer places lattice deformers on the clip's animation
      curves and binds their handles to genes; a designer then breeds populations of animated
      characters, picks any number of parents, and lets the tool filter out children that lose
      balance, collide with themselves or look alike.
    </p>
    <p>
      Good motions go into a library and out as BVH, FBX or glTF for crowds and games; the
      command line amplifies a library into thousands of filtered crowd variants.
    </p>
  </description>
  <launchable type="desktop-id">org.motionevo.motionevo.desktop</launchable>
  <provides>
    <binary>motionevo</binary>
    <binary>motionevo-cli</binary>
    <mediatype>application/x-motionevo</mediatype>
  </provides>
  <categories>
    <category>Graphics</category>
    <category>3DGraphics</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13"/>
  </releases>
</component>
