// DEM particles of the case (constant/demCloudProperties), if any, and how
// they are coupled to the liquid
autoPtr<demCloud> cloudPtr;
demFluidCoupling::couplingMode couplingMode = demFluidCoupling::couplingMode::none;
if
(
    IOobject("demCloudProperties", runTime.constant(), mesh)
   .typeHeaderOk<IOdictionary>(false)
)
{
    cloudPtr.reset(new demCloud(mesh));
    couplingMode = demFluidCoupling::readMode(cloudPtr->dict());
}
