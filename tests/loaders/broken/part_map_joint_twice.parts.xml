<parts robot="r">
  <part name="arm">
    <motor name="double" lower="-1" upper="1">
      <drive joint="shoulder"/><drive joint="shoulder" gain="2"/>
    </motor>
  </part>
</parts>
